#pragma once

#include <Eigen/Core>
#include <vector>

namespace gbc {

/// An axis-aligned bounding-box tree over a set of a mesh's triangles: each node's box holds its
/// triangles, split at the median centroid along the longest axis of their centroids' box, down
/// to leaves of at most four. The search structure of closest-point (SurfaceClosestPoint) and
/// ray (hidden_faces) queries; it keeps no reference to the mesh.
class TriangleBoxTree {
 public:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< box corner, the mesh's unit
    Eigen::Vector3d hi = Eigen::Vector3d::Zero();  ///< opposite corner
    int left = -1;   ///< child node, or -1 for a leaf
    int right = -1;  ///< child node (leaves: -1)
    int first = 0;   ///< leaf: its triangles are face(first) .. face(first + count - 1)
    int count = 0;   ///< leaf: number of triangles
  };

  /// @param vertices #V x 3.  @param faces #F x 3 zero-based indices.
  /// @param face_ids the triangles to hold (rows of faces; may be empty: no node).
  /// Indices are the caller's to check (SurfaceClosestPoint and hidden_faces do).
  TriangleBoxTree(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                  std::vector<int> face_ids);

  /// Node 0 is the root; empty when no triangle was given.
  const std::vector<Node>& nodes() const { return nodes_; }
  /// The k-th triangle in leaf order (Node::first, Node::count).
  int face(int k) const { return order_[static_cast<size_t>(k)]; }

 private:
  int build(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
            const Eigen::MatrixXd& centroids, int first, int count);
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace gbc
