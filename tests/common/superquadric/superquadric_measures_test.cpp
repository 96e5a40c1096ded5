// Gradient, radial distance, volume, bend angle, area-uniform sampling and shape classes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/mass_properties.h"
#include "superquadric/superquadric.h"
#include "superquadric/superquadric_mesh.h"
#include "superquadric/superquadric_sampling.h"
#include "superquadric/superquadric_shape.h"

#include "random_superquadric.h"

namespace gbc {
namespace {

SuperquadricParameters random_parameters(std::mt19937& rng, bool deform) {
  return test::random_superquadric_parameters(rng, deform, 0.2, 1.8);
}

TEST(SuperquadricGradient, MatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> eta(-1.4, 1.4);
  std::uniform_real_distribution<double> omega(-M_PI, M_PI);
  for (int trial = 0; trial < 60; ++trial) {
    const Superquadric sq(random_parameters(rng, trial % 2 == 1));
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d p = sq.canonical_to_world(1.1 * sq.canonical_surface_point(eta(rng), omega(rng)));
      const Eigen::Vector3d g = sq.inside_outside_gradient(p);
      const double h = 1e-6;
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(a);
        const double fd = (sq.inside_outside(p + d) - sq.inside_outside(p - d)) / (2 * h);
        ASSERT_NEAR(g(a), fd, 1e-5 * (1.0 + std::abs(fd))) << "trial " << trial << " axis " << a;
      }
    }
  }
}

TEST(SuperquadricGradient, PointsOutwardOnTheSurface) {
  std::mt19937 rng(5);
  const Superquadric sq(random_parameters(rng, true));
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d c = sq.canonical_surface_point(-1.2 + 0.05 * i, 0.4 * i);
    const Eigen::Vector3d p = sq.canonical_to_world(c);
    const Eigen::Vector3d g = sq.inside_outside_gradient(p).normalized();
    EXPECT_GT(sq.inside_outside(p + 1e-4 * g), 1.0);
    EXPECT_LT(sq.inside_outside(p - 1e-4 * g), 1.0);
  }
}

TEST(SuperquadricRadialDistance, IsEuclideanOnSpheresAndSignedElsewhere) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d::Constant(2.0);
  p.translation = Eigen::Vector3d(1, 2, 3);
  const Superquadric sphere(p);
  EXPECT_NEAR(sphere.radial_distance(Eigen::Vector3d(1, 2, 6)), 1.0, 1e-12);
  EXPECT_NEAR(sphere.radial_distance(Eigen::Vector3d(1.5, 2, 3)), -1.5, 1e-12);
  EXPECT_NEAR(sphere.radial_distance(p.translation), -2.0, 1e-12);

  std::mt19937 rng(9);
  for (int trial = 0; trial < 40; ++trial) {
    const Superquadric sq(random_parameters(rng, true));
    const Eigen::Vector3d c = sq.canonical_surface_point(0.3, 0.1 * trial);
    const Eigen::Vector3d on = sq.canonical_to_world(c);
    EXPECT_NEAR(sq.radial_distance(on), 0.0, 1e-9);
    const Eigen::Vector3d out = sq.canonical_to_world(1.2 * c);
    const Eigen::Vector3d in = sq.canonical_to_world(0.8 * c);
    // Along the ray the distance is the length of the mapped radial segment: >= the chord.
    EXPECT_GE(sq.radial_distance(out), (out - on).norm() - 1e-9);
    EXPECT_LE(sq.radial_distance(in), -(in - on).norm() + 1e-9);
  }
}

TEST(SuperquadricVolume, MatchesClosedFormsAndMeshes) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_NEAR(Superquadric(p).volume(), 4.0 / 3.0 * M_PI * 6.0, 1e-9);  // ellipsoid
  p.e1 = 0.1;
  p.e2 = 0.1;
  // Near-box: 8 a1 a2 a3 in the limit; e = 0.1 is within a few per cent.
  EXPECT_NEAR(Superquadric(p).volume() / 48.0, 1.0, 0.06);
  std::mt19937 rng(13);
  for (int trial = 0; trial < 12; ++trial) {
    SuperquadricParameters q = random_parameters(rng, trial % 2 == 0);
    q.e1 = 0.3 + 0.1 * trial;
    q.e2 = 0.5 + 0.1 * trial;
    const Superquadric sq(q);
    const double mesh_volume = [&] { const TriangleMesh m = make_superquadric_mesh(sq, 200, 400); return compute_mass_properties(m.vertices(), m.faces()).volume; }();
    EXPECT_NEAR(sq.volume() / mesh_volume, 1.0, 5e-3) << "trial " << trial;
  }
}

TEST(SuperquadricBendAngle, IsCurvatureTimesHalfLength) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(0.1, 0.1, 2.0);
  p.k = 0.25;
  EXPECT_DOUBLE_EQ(Superquadric(p).bend_angle(), 0.5);
  EXPECT_DOUBLE_EQ(Superquadric().bend_angle(), 0.0);
}

TEST(SuperquadricSampling, PointsLieOnTheSurfaceAndCoverAreaUniformly) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(1.0, 1.0, 1.0);
  p.e1 = 0.1;
  p.e2 = 0.1;  // near-cube: the parametrisation crowds at edges, area sampling must not
  const Superquadric cube(p);
  const Eigen::MatrixXd pts = sample_superquadric_surface(cube, 20000, 1);
  ASSERT_EQ(pts.rows(), 20000);
  int near_top_centre = 0;
  for (Eigen::Index i = 0; i < pts.rows(); ++i) {
    ASSERT_NEAR(cube.inside_outside(pts.row(i).transpose()), 1.0, 1e-9);
    if (pts(i, 2) > 0.99 && std::abs(pts(i, 0)) < 0.5 && std::abs(pts(i, 1)) < 0.5) ++near_top_centre;
  }
  // The central quarter of the top face is 1/24 of the cube's area.
  EXPECT_NEAR(near_top_centre / 20000.0, 1.0 / 24.0, 0.006);
  const Eigen::MatrixXd again = sample_superquadric_surface(cube, 100, 1);
  EXPECT_EQ(again, pts.topRows(100));
  EXPECT_THROW(sample_superquadric_surface(cube, -1, 1), std::invalid_argument);
}

TEST(SuperquadricShape, SevenClassesWithDocumentedThresholds) {
  auto shape_of = [](double e1, double e2, double kx, double k) {
    SuperquadricParameters p;
    p.size = Eigen::Vector3d(0.5, 0.5, 2.0);
    p.e1 = e1;
    p.e2 = e2;
    p.kx = kx;
    p.k = k;
    return classify_shape(Superquadric(p));
  };
  EXPECT_EQ(shape_of(0.1, 0.1, 0, 0), SuperquadricShape::kCuboid);
  EXPECT_EQ(shape_of(1.0, 1.0, 0, 0), SuperquadricShape::kEllipsoid);
  EXPECT_EQ(shape_of(1.0, 0.1, 0, 0), SuperquadricShape::kEllipsoid);
  EXPECT_EQ(shape_of(0.1, 1.0, 0, 0), SuperquadricShape::kCylinder);
  EXPECT_EQ(shape_of(0.1, 1.9, 0, 0), SuperquadricShape::kCuboid);  // e2 duality: a turned square
  EXPECT_EQ(shape_of(0.1, 0.1, 0.5, 0), SuperquadricShape::kTaperedCuboid);
  EXPECT_EQ(shape_of(0.1, 1.0, -0.5, 0), SuperquadricShape::kTaperedCylinder);
  EXPECT_EQ(shape_of(0.1, 0.1, 0, 0.2), SuperquadricShape::kBentCuboid);      // gamma 0.4 rad
  EXPECT_EQ(shape_of(1.0, 1.0, 0.5, 0.2), SuperquadricShape::kBentCylinder);  // bending wins
  EXPECT_EQ(shape_of(0.1, 1.0, 0.1, 0.05), SuperquadricShape::kCylinder);     // below both thresholds
  EXPECT_EQ(to_string(SuperquadricShape::kTaperedCylinder), "tapered_cylinder");
}

}  // namespace
}  // namespace gbc
