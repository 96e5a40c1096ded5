#include "geometry/k_ring.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <queue>
#include <set>
#include <vector>

#include "shapes/uv_sphere.h"
#include "test_meshes.h"

namespace gbc {
namespace {

// Graph distances from `source` by a plain BFS over a std::set adjacency (-1 = unreachable).
std::vector<int> brute_distances(const Eigen::MatrixXi& f, int nv, int source) {
  std::vector<std::set<int>> n(static_cast<std::size_t>(nv));
  for (int i = 0; i < f.rows(); ++i) {
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        if (a != b) n[static_cast<std::size_t>(f(i, a))].insert(f(i, b));
      }
    }
  }
  std::vector<int> d(static_cast<std::size_t>(nv), -1);
  std::queue<int> q;
  d[static_cast<std::size_t>(source)] = 0;
  q.push(source);
  while (!q.empty()) {
    const int u = q.front();
    q.pop();
    for (int w : n[static_cast<std::size_t>(u)]) {
      if (d[static_cast<std::size_t>(w)] < 0) {
        d[static_cast<std::size_t>(w)] = d[static_cast<std::size_t>(u)] + 1;
        q.push(w);
      }
    }
  }
  return d;
}

void expect_rings_match_brute_force(const TriangleMesh& mesh) {
  const VertexAdjacency adj = build_vertex_adjacency(mesh.faces(), mesh.num_vertices());
  KRingWalker walker(adj);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const std::vector<int> d = brute_distances(mesh.faces(), mesh.num_vertices(), v);
    for (int k = 0; k <= 6; ++k) {
      const IndexSpan ring = walker.collect(v, k);
      std::set<int> expected;
      for (int u = 0; u < mesh.num_vertices(); ++u) {
        if (d[static_cast<std::size_t>(u)] >= 0 && d[static_cast<std::size_t>(u)] <= k)
          expected.insert(u);
      }
      ASSERT_EQ(std::set<int>(ring.begin(), ring.end()), expected) << "vertex " << v << " k " << k;
      ASSERT_EQ(static_cast<std::size_t>(ring.size()), expected.size()) << "no duplicates";
      ASSERT_EQ(ring.front(), v);
      // Levels hold exactly the vertices at each distance.
      for (int level = 0; level < walker.levels(); ++level) {
        for (int i = walker.level_begin(level); i < walker.level_begin(level + 1); ++i) {
          ASSERT_EQ(d[static_cast<std::size_t>(ring[static_cast<std::size_t>(i)])], level);
        }
      }
      for (int u : ring) ASSERT_TRUE(walker.contains(u));
    }
  }
}

TEST(KRing, MatchesBruteForceBfsOnSphere) {
  expect_rings_match_brute_force(make_uv_sphere(1.0, 7, 10));
}

TEST(KRing, MatchesBruteForceBfsOnGridWithBoundary) {
  expect_rings_match_brute_force(test::make_flat_grid(9, 1.0));
}

TEST(KRing, HexagonalNumbersOnTriangularLattice) {
  // Interior vertex of a valence-6 lattice: |k-ring| = 1 + 3k(k+1) (1, 7, 19, 37, 61, 91, 127).
  const int n = 21;
  const TriangleMesh grid = test::make_flat_grid(n, 1.0);
  const VertexAdjacency adj = build_vertex_adjacency(grid.faces(), grid.num_vertices());
  const int centre = n / 2 + n * (n / 2);
  for (int k = 0; k <= 8; ++k) {
    EXPECT_EQ(static_cast<int>(k_ring(adj, centre, k).size()), 1 + 3 * k * (k + 1)) << "k " << k;
  }
}

TEST(KRing, TorusEveryVertexHasHexagonalRings) {
  const TriangleMesh torus = test::make_torus(3.0, 1.0, 40, 30);
  const VertexAdjacency adj = build_vertex_adjacency(torus.faces(), torus.num_vertices());
  const KRings rings = compute_k_rings(adj, 6);
  for (int v = 0; v < torus.num_vertices(); ++v) {
    ASSERT_EQ(rings.ring(v).size(), 1 + 3 * 6 * 7) << "vertex " << v;
    ASSERT_EQ(rings.ring(v)[0], v);
  }
}

TEST(KRing, PoleRingsOfUvSphere) {
  // The pole touches every slice, so its k-ring is the pole plus k full latitude rings.
  const int stacks = 12, slices = 16;
  const TriangleMesh sphere = make_uv_sphere(1.0, stacks, slices);
  const VertexAdjacency adj = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  for (int k = 0; k <= 6; ++k) {
    EXPECT_EQ(static_cast<int>(k_ring(adj, 0, k).size()), 1 + k * slices) << "k " << k;
  }
  // Beyond the mesh's diameter the ring is the whole sphere.
  EXPECT_EQ(static_cast<int>(k_ring(adj, 0, 100).size()), sphere.num_vertices());
}

TEST(KRing, PatchFacesAreTheStarsOfTheInnerRing) {
  const int n = 15;
  const TriangleMesh grid = test::make_flat_grid(n, 1.0);
  const VertexAdjacency adj = build_vertex_adjacency(grid.faces(), grid.num_vertices());
  KRingWalker walker(adj);
  const int centre = n / 2 + n * (n / 2);
  for (int k = 0; k <= 6; ++k) {
    const IndexSpan faces = walker.collect_patch(centre, k);
    const IndexSpan inner = walker.vertices();
    // A hexagonal patch of k rings has 6 k^2 triangles.
    EXPECT_EQ(static_cast<int>(faces.size()), 6 * k * k) << "k " << k;
    EXPECT_EQ(static_cast<int>(inner.size()), k == 0 ? 1 : 1 + 3 * (k - 1) * k);
    std::set<int> corners;
    for (int f : faces) {
      for (int c = 0; c < 3; ++c) corners.insert(grid.faces()(f, c));
    }
    if (k > 0) {
      EXPECT_EQ(static_cast<int>(corners.size()), 1 + 3 * k * (k + 1));
    }
    EXPECT_EQ(std::set<int>(faces.begin(), faces.end()).size(),
              static_cast<std::size_t>(faces.size()))
        << "each face once";
  }
}

TEST(KRing, RejectsBadArguments) {
  const TriangleMesh grid = test::make_flat_grid(3, 1.0);
  const VertexAdjacency adj = build_vertex_adjacency(grid.faces(), grid.num_vertices());
  EXPECT_THROW(k_ring(adj, 9, 1), std::invalid_argument);
  EXPECT_THROW(k_ring(adj, -1, 1), std::invalid_argument);
  EXPECT_THROW(k_ring(adj, 0, -1), std::invalid_argument);
  EXPECT_THROW(compute_k_rings(adj, -2), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
