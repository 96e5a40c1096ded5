#include "segmentation/surface_closest_point.h"

#include <gtest/gtest.h>

#include <random>

#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

TEST(SurfaceClosestPoint, TriangleRegions) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closest_point_on_triangle({0.2, 0.2, 3}, a, b, c).isApprox(Eigen::Vector3d(0.2, 0.2, 0)));
  EXPECT_TRUE(closest_point_on_triangle({-1, -1, 0}, a, b, c).isApprox(a));
  EXPECT_TRUE(closest_point_on_triangle({0.5, -2, 1}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closest_point_on_triangle({3, -0.5, 0}, a, b, c).isApprox(b));
}

TEST(SurfaceClosestPoint, MatchesBruteForceOnASphere) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 12, 24);
  const SurfaceClosestPoint tree(sphere.vertices(), sphere.faces());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    double best = 1e30;
    for (int f = 0; f < sphere.num_faces(); ++f) {
      const Eigen::Vector3d p = closest_point_on_triangle(
          q, sphere.vertices().row(sphere.faces()(f, 0)).transpose(),
          sphere.vertices().row(sphere.faces()(f, 1)).transpose(),
          sphere.vertices().row(sphere.faces()(f, 2)).transpose());
      best = std::min(best, (p - q).squaredNorm());
    }
    EXPECT_NEAR(tree.closest(q).squared_distance, best, 1e-15);
  }
}

TEST(SurfaceClosestPoint, LongThinTriangleBeatsNearestVertex) {
  // A sliver 1 m long: the query lies on it, far from all three corners.
  Eigen::MatrixXd v(4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 0.01, 0, 0.5, 0.3, 0;
  Eigen::MatrixXi f(2, 3);
  f << 0, 1, 2, 2, 1, 3;
  const SurfaceClosestPoint tree(v, f);
  const auto hit = tree.closest({0.5, 0.004, 0.0});
  EXPECT_EQ(hit.face, 0);
  EXPECT_NEAR(hit.squared_distance, 0.0, 1e-20);
}

TEST(SurfaceClosestPoint, RejectsEmptyMesh) {
  EXPECT_THROW(SurfaceClosestPoint(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
