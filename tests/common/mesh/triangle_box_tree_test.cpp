// TriangleBoxTree: the BoxTree of triangles shared by closest-point and ray queries.
#include "mesh/triangle_box_tree.h"

#include <gtest/gtest.h>

#include <vector>

#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

// The tree's shape is BoxTree's (box_tree_test); here: the leaves hold exactly the given
// triangles, each once, inside its leaf's box.
TEST(TriangleBoxTree, EveryGivenTriangleIsInOneLeafWhoseBoxHoldsIt) {
  const TriangleMesh s = make_uv_sphere(0.05, 16, 32);
  std::vector<int> ids;
  for (int f = 0; f < static_cast<int>(s.faces().rows()); f += 2) ids.push_back(f);  // a subset
  const TriangleBoxTree tree(s.vertices(), s.faces(), ids);
  ASSERT_FALSE(tree.nodes().empty());
  std::vector<int> seen(static_cast<size_t>(s.faces().rows()), 0);
  for (const TriangleBoxTree::Node& leaf : tree.nodes()) {
    if (leaf.left >= 0) continue;
    for (int k = leaf.first; k < leaf.first + leaf.count; ++k) {
      const int f = tree.face(k);
      ++seen[static_cast<size_t>(f)];
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d p = s.vertices().row(s.faces()(f, c)).transpose();
        EXPECT_TRUE((p.array() >= leaf.lo.array()).all() && (p.array() <= leaf.hi.array()).all()) << "face " << f;
      }
    }
  }
  for (int f = 0; f < static_cast<int>(s.faces().rows()); ++f) EXPECT_EQ(seen[static_cast<size_t>(f)], f % 2 == 0 ? 1 : 0);
}

TEST(TriangleBoxTree, NoTriangleNoNode) {
  const TriangleMesh s = make_uv_sphere(0.05, 6, 12);
  EXPECT_TRUE(TriangleBoxTree(s.vertices(), s.faces(), {}).nodes().empty());
}

}  // namespace
}  // namespace gbc
