// TriangleBoxTree: the bounding-box tree shared by closest-point and ray queries.
#include "mesh/triangle_box_tree.h"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

TEST(TriangleBoxTree, EveryTriangleIsInOneLeafWhoseBoxesHoldIt) {
  const TriangleMesh s = make_uv_sphere(0.05, 16, 32);
  std::vector<int> ids;
  for (int f = 0; f < static_cast<int>(s.faces().rows()); f += 2) ids.push_back(f);  // a subset
  const TriangleBoxTree tree(s.vertices(), s.faces(), ids);
  const auto& nodes = tree.nodes();
  ASSERT_FALSE(nodes.empty());
  std::vector<int> seen(static_cast<size_t>(s.faces().rows()), 0);
  // Walk from the root: leaves of at most 4, every triangle inside every box on its path.
  std::function<void(int, std::vector<int>&)> walk = [&](int id, std::vector<int>& path) {
    const TriangleBoxTree::Node& n = nodes[static_cast<size_t>(id)];
    path.push_back(id);
    if (n.left < 0) {
      EXPECT_LE(n.count, 4);
      EXPECT_GE(n.count, 1);
      for (int k = n.first; k < n.first + n.count; ++k) {
        const int f = tree.face(k);
        ++seen[static_cast<size_t>(f)];
        for (int c = 0; c < 3; ++c) {
          const Eigen::Vector3d p = s.vertices().row(s.faces()(f, c)).transpose();
          for (int box : path) {
            EXPECT_TRUE((p.array() >= nodes[static_cast<size_t>(box)].lo.array()).all() &&
                        (p.array() <= nodes[static_cast<size_t>(box)].hi.array()).all())
                << "face " << f << " outside node " << box;
          }
        }
      }
    } else {
      walk(n.left, path);
      walk(n.right, path);
    }
    path.pop_back();
  };
  std::vector<int> path;
  walk(0, path);
  for (int f = 0; f < static_cast<int>(s.faces().rows()); ++f) EXPECT_EQ(seen[static_cast<size_t>(f)], f % 2 == 0 ? 1 : 0);
}

TEST(TriangleBoxTree, NoTriangleNoNode) {
  const TriangleMesh s = make_uv_sphere(0.05, 6, 12);
  EXPECT_TRUE(TriangleBoxTree(s.vertices(), s.faces(), {}).nodes().empty());
}

}  // namespace
}  // namespace gbc
