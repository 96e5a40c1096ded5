#include "mesh/triangle_box_tree.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace gbc {

TriangleBoxTree::TriangleBoxTree(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces, std::vector<int> face_ids)
    : order_(std::move(face_ids)) {
  if (order_.empty()) return;
  Eigen::MatrixXd centroids(faces.rows(), 3);
  for (int f : order_) {
    centroids.row(f) = (vertices.row(faces(f, 0)) + vertices.row(faces(f, 1)) + vertices.row(faces(f, 2))) / 3.0;
  }
  nodes_.reserve(order_.size() / 2 + 2);
  build(vertices, faces, centroids, 0, static_cast<int>(order_.size()));
}

int TriangleBoxTree::build(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                           const Eigen::Ref<const Eigen::MatrixXi>& faces, const Eigen::MatrixXd& centroids, int first,
                           int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Eigen::Vector3d clo = lo, chi = hi;
  for (int k = first; k < first + count; ++k) {
    const int f = order_[static_cast<size_t>(k)];
    for (int c = 0; c < 3; ++c) {
      lo = lo.cwiseMin(vertices.row(faces(f, c)).transpose());
      hi = hi.cwiseMax(vertices.row(faces(f, c)).transpose());
    }
    clo = clo.cwiseMin(centroids.row(f).transpose());
    chi = chi.cwiseMax(centroids.row(f).transpose());
  }
  nodes_[static_cast<size_t>(id)].lo = lo;
  nodes_[static_cast<size_t>(id)].hi = hi;
  if (count <= 4) {
    nodes_[static_cast<size_t>(id)].first = first;
    nodes_[static_cast<size_t>(id)].count = count;
    return id;
  }
  Eigen::Index axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int x, int y) { return centroids(x, axis) < centroids(y, axis); });
  const int left = build(vertices, faces, centroids, first, half);
  const int right = build(vertices, faces, centroids, first + half, count - half);
  nodes_[static_cast<size_t>(id)].left = left;
  nodes_[static_cast<size_t>(id)].right = right;
  return id;
}

}  // namespace gbc
