#include "mesh/triangle_box_tree.h"

#include <utility>

namespace gbc {

TriangleBoxTree::TriangleBoxTree(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces, std::vector<int> face_ids)
    : face_ids_(std::move(face_ids)), tree_(build(vertices, faces, face_ids_)) {}

BoxTree TriangleBoxTree::build(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                               const Eigen::Ref<const Eigen::MatrixXi>& faces, const std::vector<int>& face_ids) {
  const Eigen::Index n = static_cast<Eigen::Index>(face_ids.size());
  Eigen::MatrixXd lo(n, 3), hi(n, 3), centroids(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int f = face_ids[static_cast<size_t>(i)];
    const Eigen::RowVector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)), c = vertices.row(faces(f, 2));
    lo.row(i) = a.cwiseMin(b).cwiseMin(c);
    hi.row(i) = a.cwiseMax(b).cwiseMax(c);
    centroids.row(i) = (a + b + c) / 3.0;
  }
  return BoxTree(lo, hi, centroids);
}

}  // namespace gbc
