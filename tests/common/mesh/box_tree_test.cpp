// BoxTree: the median-split bounding-box tree under TriangleBoxTree and hidden_faces.
#include "mesh/box_tree.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <vector>

namespace gbc {
namespace {

TEST(BoxTree, EveryItemIsInOneLeafAndEveryBoxOnItsPathHoldsIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> corner(-1.0, 1.0), extent(0.0, 0.3);
  const int n = 203;
  Eigen::MatrixXd lo(n, 3), hi(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      lo(i, a) = corner(rng);
      hi(i, a) = lo(i, a) + extent(rng);
    }
  }
  const BoxTree tree(lo, hi, 0.5 * (lo + hi));
  const auto& nodes = tree.nodes();
  ASSERT_FALSE(nodes.empty());
  std::vector<int> seen(static_cast<size_t>(n), 0);
  std::function<void(int, std::vector<int>&)> walk = [&](int id, std::vector<int>& path) {
    const BoxTree::Node& node = nodes[static_cast<size_t>(id)];
    path.push_back(id);
    if (node.left < 0) {
      EXPECT_GE(node.count, 1);
      EXPECT_LE(node.count, 4);
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int i = tree.item(k);
        ++seen[static_cast<size_t>(i)];
        for (int box : path) {
          EXPECT_TRUE((lo.row(i).transpose().array() >= nodes[static_cast<size_t>(box)].lo.array()).all() &&
                      (hi.row(i).transpose().array() <= nodes[static_cast<size_t>(box)].hi.array()).all())
              << "item " << i << " outside node " << box;
        }
      }
    } else {
      walk(node.left, path);
      walk(node.right, path);
    }
    path.pop_back();
  };
  std::vector<int> path;
  walk(0, path);
  for (int i = 0; i < n; ++i) EXPECT_EQ(seen[static_cast<size_t>(i)], 1) << "item " << i;
  // The median split keeps it balanced: about n / 2 nodes for leaves of up to four.
  EXPECT_LT(nodes.size(), static_cast<size_t>(n));
}

TEST(BoxTree, NoItemNoNode) {
  const Eigen::MatrixXd none(0, 3);
  EXPECT_TRUE(BoxTree(none, none, none).nodes().empty());
}

}  // namespace
}  // namespace gbc
