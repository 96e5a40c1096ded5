#include "segmentation/surface_closest_point.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gbc {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // degenerate triangle: any corner is as good (edges were tried)
  return a + ab * (vb / sum) + ac * (vc / sum);
}

namespace {

// Validates before the tree is built (the initialiser list needs the faces in range).
const Eigen::Ref<const Eigen::MatrixXi>& checked_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                                       const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  if (vertices.cols() != 3 || faces.cols() != 3 || faces.rows() == 0) {
    throw std::invalid_argument("SurfaceClosestPoint: expected #V x 3 vertices and #F x 3 faces "
                                "with #F >= 1; got " + std::to_string(vertices.rows()) + " x " +
                                std::to_string(vertices.cols()) + " and " +
                                std::to_string(faces.rows()) + " x " + std::to_string(faces.cols()));
  }
  if (faces.minCoeff() < 0 || faces.maxCoeff() >= vertices.rows()) {
    throw std::invalid_argument("SurfaceClosestPoint: face index out of [0, " +
                                std::to_string(vertices.rows()) + ")");
  }
  return faces;
}

std::vector<int> all_faces(Eigen::Index count) {
  std::vector<int> ids(static_cast<size_t>(count));
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

}  // namespace

SurfaceClosestPoint::SurfaceClosestPoint(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                         const Eigen::Ref<const Eigen::MatrixXi>& faces)
    : vertices_(vertices),
      faces_(checked_faces(vertices, faces)),
      tree_(vertices_, faces_, all_faces(faces.rows())) {}

SurfaceClosestPoint::Hit SurfaceClosestPoint::closest(const Eigen::Vector3d& q) const {
  using Node = TriangleBoxTree::Node;
  const std::vector<Node>& nodes = tree_.nodes();
  auto box_distance = [&](const Node& node) {
    const Eigen::Vector3d d = (node.lo - q).cwiseMax(q - node.hi).cwiseMax(0.0);
    return d.squaredNorm();
  };
  Hit best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes[static_cast<size_t>(stack[--top])];
    if (box_distance(node) >= best.squared_distance) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int f = tree_.face(k);
        const Eigen::Vector3d p = closest_point_on_triangle(
            q, vertices_.row(faces_(f, 0)).transpose(), vertices_.row(faces_(f, 1)).transpose(),
            vertices_.row(faces_(f, 2)).transpose());
        const double d2 = (p - q).squaredNorm();
        if (d2 < best.squared_distance) {
          best.squared_distance = d2;
          best.face = f;
          best.point = p;
        }
      }
      continue;
    }
    // Nearer child last so it is popped first.
    const Node& l = nodes[static_cast<size_t>(node.left)];
    const Node& r = nodes[static_cast<size_t>(node.right)];
    if (box_distance(l) < box_distance(r)) {
      stack[top++] = node.right;
      stack[top++] = node.left;
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return best;
}

}  // namespace gbc
