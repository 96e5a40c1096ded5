#include "geometry/vertex_adjacency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "shapes/uv_sphere.h"
#include "test_meshes.h"

namespace gbc {
namespace {

// Reference adjacency from std::set, the obvious way.
std::vector<std::set<int>> brute_neighbours(const Eigen::MatrixXi& f, int nv) {
  std::vector<std::set<int>> n(static_cast<std::size_t>(nv));
  for (int i = 0; i < f.rows(); ++i) {
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        if (a != b) n[static_cast<std::size_t>(f(i, a))].insert(f(i, b));
      }
    }
  }
  return n;
}

void expect_matches_brute_force(const TriangleMesh& mesh) {
  const VertexAdjacency adj = build_vertex_adjacency(mesh.faces(), mesh.num_vertices());
  const auto ref = brute_neighbours(mesh.faces(), mesh.num_vertices());
  ASSERT_EQ(adj.num_vertices(), mesh.num_vertices());
  ASSERT_EQ(adj.num_faces, mesh.num_faces());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const IndexSpan n = adj.neighbours(v);
    EXPECT_TRUE(std::is_sorted(n.begin(), n.end()));
    EXPECT_EQ(std::vector<int>(n.begin(), n.end()),
              std::vector<int>(ref[static_cast<std::size_t>(v)].begin(),
                               ref[static_cast<std::size_t>(v)].end()))
        << "vertex " << v;
    for (int f : adj.faces(v)) {
      const auto row = mesh.faces().row(f);
      EXPECT_TRUE(row(0) == v || row(1) == v || row(2) == v) << "face " << f << " vertex " << v;
    }
  }
  EXPECT_EQ(static_cast<int>(adj.vf_indices.size()), 3 * mesh.num_faces());
}

TEST(VertexAdjacency, MatchesBruteForceOnSphere) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 6, 9);
  expect_matches_brute_force(sphere);
  const VertexAdjacency adj = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  EXPECT_EQ(adj.num_boundary_edges, 0);
  EXPECT_EQ(adj.num_boundary_vertices, 0);
  EXPECT_EQ(adj.num_non_manifold_edges, 0);
  EXPECT_EQ(adj.neighbours(0).size(), 9) << "pole touches every slice";
}

TEST(VertexAdjacency, GridBoundaryAndValence) {
  const int n = 7;
  const TriangleMesh grid = test::make_flat_grid(n, 1.0);
  expect_matches_brute_force(grid);
  const VertexAdjacency adj = build_vertex_adjacency(grid.faces(), grid.num_vertices());
  EXPECT_EQ(adj.num_boundary_edges, 4 * (n - 1));
  EXPECT_EQ(adj.num_boundary_vertices, 4 * (n - 1));
  const int centre = n / 2 + n * (n / 2);
  EXPECT_EQ(adj.neighbours(centre).size(), 6);
  EXPECT_EQ(adj.faces(centre).size(), 6);
  EXPECT_FALSE(adj.is_boundary(centre));
  EXPECT_TRUE(adj.is_boundary(0));
}

TEST(VertexAdjacency, CountsNonManifoldAndIsolated) {
  // Three triangles share edge (0, 1); vertex 5 is in no face.
  Eigen::MatrixXi f(3, 3);
  f << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const VertexAdjacency adj = build_vertex_adjacency(f, 6);
  EXPECT_EQ(adj.num_non_manifold_edges, 1);
  EXPECT_EQ(adj.num_isolated_vertices, 1);
  EXPECT_TRUE(adj.neighbours(5).empty());
}

TEST(VertexAdjacency, RejectsIndexOutOfRange) {
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 7;
  try {
    build_vertex_adjacency(f, 3);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(0, 1, 7)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(build_vertex_adjacency(f, -1), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
