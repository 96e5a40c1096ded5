#include "geometry/gaussian_curvature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shapes/uv_sphere.h"
#include "test_meshes.h"

namespace gbc {
namespace {

double median(Eigen::VectorXd x) {
  std::vector<double> v(x.data(), x.data() + x.size());
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

TEST(GaussianCurvature, PositiveEverywhereOnSphere) {
  const double r = 0.05;
  const TriangleMesh sphere = make_uv_sphere(r, 40, 80);
  const GaussianCurvatureResult k = compute_gaussian_curvature(sphere.vertices(), sphere.faces());
  EXPECT_EQ(k.num_negative, 0);
  EXPECT_GT(k.curvature.minCoeff(), 0.0);
  EXPECT_NEAR(median(k.curvature) * r * r, 1.0, 0.02) << "~1/r^2";
  EXPECT_EQ(k.num_boundary_vertices, 0);
}

TEST(GaussianCurvature, GaussBonnetOnClosedMeshes) {
  const TriangleMesh sphere = make_uv_sphere(2.0, 9, 13);
  EXPECT_NEAR(compute_gaussian_curvature(sphere.vertices(), sphere.faces()).total_angle_deficit,
              4.0 * M_PI, 1e-9);
  const TriangleMesh torus = test::make_torus(3.0, 1.0, 30, 20);
  EXPECT_NEAR(compute_gaussian_curvature(torus.vertices(), torus.faces()).total_angle_deficit, 0.0,
              1e-9)
      << "chi(torus) = 0";
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.6, 12, 24);
  EXPECT_NEAR(compute_gaussian_curvature(u.mesh.vertices(), u.mesh.faces()).total_angle_deficit,
              4.0 * M_PI, 1e-9);
}

TEST(GaussianCurvature, FlatGridZeroInsideAndBoundaryByTurningAngle) {
  const int n = 11;
  const TriangleMesh grid = test::make_flat_grid(n, 1.0);
  const GaussianCurvatureResult k = compute_gaussian_curvature(grid.vertices(), grid.faces());
  EXPECT_EQ(k.num_boundary_vertices, 4 * (n - 1));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int v = i + n * j;
      const bool corner = (i == 0 || i == n - 1) && (j == 0 || j == n - 1);
      // Interior and straight-border vertices are flat; the corners turn by pi/2.
      EXPECT_NEAR(k.angle_deficit(v), corner ? M_PI / 2 : 0.0, 1e-12) << i << "," << j;
    }
  }
  EXPECT_NEAR(k.total_angle_deficit, 2.0 * M_PI, 1e-9) << "Gauss-Bonnet for a disc, chi = 1";

  GaussianCurvatureOptions zero;
  zero.boundary = BoundaryCurvature::kZero;
  const GaussianCurvatureResult kz =
      compute_gaussian_curvature(grid.vertices(), grid.faces(), zero);
  EXPECT_NEAR(kz.curvature.cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(GaussianCurvature, NegativeAtSaddleCentre) {
  // z = x^2 - y^2 has K = -4 / (1 + 4x^2 + 4y^2)^2, so -4 at the origin.
  const int n = 41;
  const TriangleMesh saddle =
      test::make_height_field(n, 0.5, [](double x, double y) { return x * x - y * y; });
  const GaussianCurvatureResult k = compute_gaussian_curvature(saddle.vertices(), saddle.faces());
  const int centre = n / 2 + n * (n / 2);
  EXPECT_LT(k.curvature(centre), 0.0);
  EXPECT_NEAR(k.curvature(centre), -4.0, 0.4);
}

TEST(GaussianCurvature, TorusInnerEquatorHyperbolicOuterElliptic) {
  const int nu = 60, nv = 30;
  const TriangleMesh torus = test::make_torus(3.0, 1.0, nu, nv);
  const GaussianCurvatureResult k = compute_gaussian_curvature(torus.vertices(), torus.faces());
  for (int i = 0; i < nu; ++i) {
    // K = cos(v) / (r (R + r cos v)): 1/4 outside (v = 0), -1/2 inside (v = pi).
    EXPECT_NEAR(k.curvature(i), 0.25, 0.02);
    EXPECT_NEAR(k.curvature(i + nu * (nv / 2)), -0.5, 0.04);
  }
}

TEST(GaussianCurvature, ScalesAsInverseSquare) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 10, 20);
  const Eigen::MatrixXd mm = sphere.vertices() * 1000.0;
  const GaussianCurvatureResult a = compute_gaussian_curvature(sphere.vertices(), sphere.faces());
  const GaussianCurvatureResult b = compute_gaussian_curvature(mm, sphere.faces());
  EXPECT_LT((a.curvature - b.curvature * 1e6).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(GaussianCurvature, RejectsBadInput) {
  Eigen::MatrixXd v(3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 3;
  try {
    compute_gaussian_curvature(v, f);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("face 0 = (0, 1, 3)"), std::string::npos) << e.what();
  }
  f << 0, 1, 2;
  v(1, 2) = std::nan("");
  EXPECT_THROW(compute_gaussian_curvature(v, f), std::invalid_argument);
  EXPECT_THROW(compute_gaussian_curvature(Eigen::MatrixXd::Zero(3, 2), f), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
