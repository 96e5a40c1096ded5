#pragma once

#include <Eigen/Core>
#include <vector>

#include "mesh/box_tree.h"

namespace gbc {

/// A BoxTree over a set of a mesh's triangles: each triangle's box holds its three vertices and
/// its centroid is the split key. The search structure of closest-point (SurfaceClosestPoint)
/// and ray (hidden_faces) queries; it keeps no reference to the mesh.
class TriangleBoxTree {
 public:
  using Node = BoxTree::Node;

  /// @param vertices #V x 3.  @param faces #F x 3 zero-based indices.
  /// @param face_ids the triangles to hold (rows of faces; may be empty: no node).
  /// Indices are the caller's to check (SurfaceClosestPoint and hidden_faces do).
  TriangleBoxTree(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                  std::vector<int> face_ids);

  /// Node 0 is the root; empty when no triangle was given.
  const std::vector<Node>& nodes() const { return tree_.nodes(); }
  /// The k-th triangle in leaf order (Node::first, Node::count).
  int face(int k) const { return face_ids_[static_cast<size_t>(tree_.item(k))]; }

 private:
  static BoxTree build(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                       const std::vector<int>& face_ids);
  std::vector<int> face_ids_;
  BoxTree tree_;
};

}  // namespace gbc
