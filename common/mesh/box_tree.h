#pragma once

#include <Eigen/Core>
#include <vector>

namespace gbc {

/// An axis-aligned bounding-box tree over items given by their boxes: each node's box holds its
/// items' boxes, split at the median item centre along the longest axis of their centres' box,
/// down to leaves of at most four. What TriangleBoxTree (triangles) and hidden_faces (the boxes
/// of a mesh's closed components) search; it keeps no reference to the arrays.
class BoxTree {
 public:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< box corner, the items' unit
    Eigen::Vector3d hi = Eigen::Vector3d::Zero();  ///< opposite corner
    int left = -1;   ///< child node, or -1 for a leaf
    int right = -1;  ///< child node (leaves: -1)
    int first = 0;   ///< leaf: its items are item(first) .. item(first + count - 1)
    int count = 0;   ///< leaf: number of items
  };

  /// @param lo      #items x 3 lower box corners.  @param hi #items x 3 upper corners (>= lo).
  /// @param centres #items x 3 split keys (a triangle's centroid, a box's centre).
  /// No item (0 rows): no node. Shapes are the caller's to match (TriangleBoxTree, hidden_faces).
  BoxTree(const Eigen::Ref<const Eigen::MatrixXd>& lo, const Eigen::Ref<const Eigen::MatrixXd>& hi,
          const Eigen::Ref<const Eigen::MatrixXd>& centres);

  /// Node 0 is the root; empty when there is no item.
  const std::vector<Node>& nodes() const { return nodes_; }
  /// The k-th item (a row of the constructor's arrays) in leaf order (Node::first, Node::count).
  int item(int k) const { return order_[static_cast<size_t>(k)]; }

 private:
  int build(const Eigen::Ref<const Eigen::MatrixXd>& lo, const Eigen::Ref<const Eigen::MatrixXd>& hi,
            const Eigen::Ref<const Eigen::MatrixXd>& centres, int first, int count);
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace gbc
