#include "geometry/concaveness.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shapes/uv_sphere.h"
#include "test_meshes.h"

namespace gbc {
namespace {

TEST(Concaveness, SphereVerticesConvex) {
  const TriangleMesh sphere = make_uv_sphere(0.1, 30, 60);
  const ConcavenessResult c = compute_concaveness(sphere.vertices(), sphere.faces());
  EXPECT_EQ(c.num_concave, 0);
  EXPECT_LT(c.signed_distance.maxCoeff(), 0.0);
  EXPECT_EQ(c.num_undefined, 0);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    // The average-plane normal points outward, along the radius.
    EXPECT_GT(c.plane_normals.row(v).dot(sphere.vertices().row(v).normalized()), 0.99);
  }
}

TEST(Concaveness, InsideOutSphereConcave) {
  // Reversed winding turns the outside in: every vertex becomes concave.
  const TriangleMesh sphere = make_uv_sphere(0.1, 12, 24);
  Eigen::MatrixXi flipped = sphere.faces();
  flipped.col(1).swap(flipped.col(2));
  EXPECT_EQ(compute_concaveness(sphere.vertices(), flipped).num_concave, sphere.num_vertices());
}

TEST(Concaveness, ValleyCreaseConcaveRidgeConvex) {
  // z = 0.5 |x|: a V-shaped valley along x = 0, the outside above (faces wound toward +z).
  const int n = 21;
  const TriangleMesh valley =
      test::make_height_field(n, 1.0, [](double x, double) { return 0.5 * std::abs(x); });
  const TriangleMesh ridge =
      test::make_height_field(n, 1.0, [](double x, double) { return -0.5 * std::abs(x); });
  const ConcavenessResult cv = compute_concaveness(valley.vertices(), valley.faces());
  const ConcavenessResult cr = compute_concaveness(ridge.vertices(), ridge.faces());
  const int i = n / 2;
  for (int j = 1; j + 1 < n; ++j) {
    EXPECT_GT(cv.signed_distance(i + n * j), 0.0) << "valley crease is concave, row " << j;
    EXPECT_LT(cr.signed_distance(i + n * j), 0.0) << "ridge crease is convex, row " << j;
    EXPECT_GT(cv.scaled(i + n * j), 0.01);
  }
  // Away from the crease the sheet is flat: |d_s| ~ 0.
  EXPECT_NEAR(cv.signed_distance(3 + n * (n / 2)), 0.0, 1e-12);
}

TEST(Concaveness, TwoSphereUnionCreaseConcaveCapsConvex) {
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.6, 20, 40);
  const ConcavenessResult c = compute_concaveness(u.mesh.vertices(), u.mesh.faces());
  for (int v = 0; v < u.mesh.num_vertices(); ++v) {
    const int row = u.row_of(v);
    if (row == u.crease_row) {
      EXPECT_GT(c.signed_distance(v), 0.0) << "crease vertex " << v;
    } else if (row < 0 || std::abs(row - u.crease_row) >= 2) {
      EXPECT_LT(c.signed_distance(v), 0.0) << "cap vertex " << v << " row " << row;
    }
  }
}

TEST(Concaveness, ScaledVersionIsScaleFree) {
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.5, 10, 20);
  const ConcavenessResult a = compute_concaveness(u.mesh.vertices(), u.mesh.faces());
  const Eigen::MatrixXd mm = u.mesh.vertices() * 1000.0;
  const ConcavenessResult b = compute_concaveness(mm, u.mesh.faces());
  EXPECT_NEAR(b.mean_edge_length, 1000.0 * a.mean_edge_length, 1e-9 * b.mean_edge_length);
  EXPECT_LT((a.scaled - b.scaled).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.signed_distance * 1000.0 - b.signed_distance).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Concaveness, IsolatedVertexUndefined) {
  Eigen::MatrixXd v(4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5;
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 2;
  const ConcavenessResult c = compute_concaveness(v, f);
  EXPECT_EQ(c.num_undefined, 1);
  EXPECT_EQ(c.signed_distance(3), 0.0);
}

}  // namespace
}  // namespace gbc
