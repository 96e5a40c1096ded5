#include "superquadric/superquadric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "mesh/mass_properties.h"
#include "mesh/mesh_topology.h"
#include "superquadric/superquadric_deformation.h"
#include "superquadric/superquadric_mesh.h"

#include "random_superquadric.h"

namespace gbc {
namespace {

SuperquadricParameters random_parameters(std::mt19937& rng, bool deform) {
  return test::random_superquadric_parameters(rng, deform, 0.1, 1.9);
}

TEST(Superquadric, SurfacePointsSatisfyInsideOutside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> eta(-M_PI / 2, M_PI / 2);
  std::uniform_real_distribution<double> omega(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    const Superquadric sq(random_parameters(rng, /*deform=*/trial % 2 == 1));
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d p = sq.surface_point(eta(rng), omega(rng));
      ASSERT_NEAR(sq.inside_outside(p), 1.0, 1e-9) << "trial " << trial << " point " << p.transpose();
    }
  }
}

TEST(Superquadric, InsideOutsideIsBelowOneInsideAndAboveOutside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> eta(-M_PI / 2, M_PI / 2);
  std::uniform_real_distribution<double> omega(-M_PI, M_PI);
  for (int trial = 0; trial < 100; ++trial) {
    const Superquadric sq(random_parameters(rng, true));
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d c = sq.canonical_surface_point(eta(rng), omega(rng));
      EXPECT_LT(sq.inside_outside(sq.canonical_to_world(0.9 * c)), 1.0);
      EXPECT_GT(sq.inside_outside(sq.canonical_to_world(1.1 * c)), 1.0);
      // F = f^e1 scales as s^2 along canonical rays (the radial scale is homogeneous, degree 1).
      EXPECT_NEAR(sq.radial_scale(sq.canonical_to_world(0.5 * c)), 0.5, 1e-9);
    }
  }
}

TEST(Superquadric, InverseTaperingAndBendingInvertTheForwardMaps) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
    const double a3 = 1.0 + unit(rng);
    const double kx = coord(rng) * 0.9;
    const double ky = coord(rng) * 0.9;
    const Eigen::Vector3d tapered = apply_tapering(p, kx, ky, a3);
    EXPECT_LT((invert_tapering(tapered, kx, ky, a3) - p).norm(), 1e-12);
    // Bending is one-to-one for k r < 1 and |k z| < pi; |r| <= sqrt(2) here.
    const double k = 0.65 * unit(rng);
    const double alpha = coord(rng) * M_PI;
    const Eigen::Vector3d bent = apply_bending(p, k, alpha);
    EXPECT_LT((invert_bending(bent, k, alpha) - p).norm(), 1e-12) << "k " << k;
    // Whole model, within its canonical bounding box (where the deformations are one-to-one).
    const Superquadric sq(random_parameters(rng, true));
    const Eigen::Vector3d c = p.cwiseProduct(sq.size());
    EXPECT_LT((sq.world_to_canonical(sq.canonical_to_world(c)) - c).norm(), 1e-10);
  }
}

TEST(Superquadric, BendingTurnsTheAxisIntoAnArcOfRadiusOneOverK) {
  const double k = 2.0;
  const double alpha = 0.7;
  const Eigen::Vector3d centre(std::cos(alpha) / k, std::sin(alpha) / k, 0.0);
  for (double z = -1.2; z <= 1.2; z += 0.1) {
    const Eigen::Vector3d bent = apply_bending(Eigen::Vector3d(0, 0, z), k, alpha);
    EXPECT_NEAR((bent - centre).norm(), 1.0 / k, 1e-12);
    // The turned angle is gamma = k z (arc length preserved along the axis).
    EXPECT_NEAR(std::atan2(bent.z(), 1.0 / k - (bent - Eigen::Vector3d(0, 0, bent.z())).norm()),
                k * z, 1e-12);
  }
  // Vanishing curvature is the identity, without cancellation.
  const Eigen::Vector3d p(0.3, -0.2, 0.8);
  EXPECT_LT((apply_bending(p, 1e-12, alpha) - p).norm(), 1e-11);
  EXPECT_LT((invert_bending(p, 1e-12, alpha) - p).norm(), 1e-11);
}

TEST(Superquadric, TaperingScalesCrossSectionLinearlyInZ) {
  const Eigen::Vector3d top = apply_tapering(Eigen::Vector3d(1.0, 1.0, 2.0), 0.5, -0.25, 2.0);
  EXPECT_DOUBLE_EQ(top.x(), 1.5);
  EXPECT_DOUBLE_EQ(top.y(), 0.75);
  EXPECT_DOUBLE_EQ(top.z(), 2.0);
}

TEST(Superquadric, MeshIsWatertightOutwardWithAnalyticVolume) {
  struct Case {
    const char* name;
    SuperquadricParameters p;
    double volume;  // analytic
  };
  const double a = 0.03, b = 0.02, c = 0.05;
  SuperquadricParameters ellipsoid;
  ellipsoid.size = {a, b, c};
  SuperquadricParameters tapered = ellipsoid;
  tapered.kx = 0.6;
  tapered.ky = 0.5;
  SuperquadricParameters bent = ellipsoid;
  bent.k = 10.0;
  bent.alpha = 0.4;
  SuperquadricParameters boxy = ellipsoid;
  boxy.e1 = 0.5;
  boxy.e2 = 0.5;
  const double ellipsoid_volume = 4.0 / 3.0 * M_PI * a * b * c;
  // Superellipsoid volume 2 a1 a2 a3 e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2) (Jaklic et al. 2000).
  auto beta = [](double x, double y) { return std::tgamma(x) * std::tgamma(y) / std::tgamma(x + y); };
  const double boxy_volume = 2.0 * a * b * c * 0.25 * beta(1.25, 0.5) * beta(0.25, 0.25);
  const Case cases[] = {
      {"ellipsoid", ellipsoid, ellipsoid_volume},
      // Tapering multiplies each slice by (1 + kx z/c)(1 + ky z/c): V = V0 (1 + kx ky / 5).
      {"tapered", tapered, ellipsoid_volume * (1.0 + 0.6 * 0.5 / 5.0)},
      // Bending scales volume by (1 - k r), whose integral vanishes for a shape symmetric in r.
      {"bent", bent, ellipsoid_volume},
      {"boxy", boxy, boxy_volume},
  };
  for (const Case& test_case : cases) {
    SuperquadricParameters p = test_case.p;
    p.rotation = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    p.translation = Eigen::Vector3d(0.1, -0.2, 0.3);
    const TriangleMesh mesh = make_superquadric_mesh(Superquadric(p), 200, 400);
    const MeshTopology topology = analyze_topology(mesh.faces(), mesh.num_vertices());
    EXPECT_TRUE(topology.watertight) << test_case.name;
    EXPECT_EQ(topology.components, 1) << test_case.name;
    const MassProperties props = compute_mass_properties(mesh.vertices(), mesh.faces());
    EXPECT_GT(props.volume, 0.0) << test_case.name << " is wound outward";
    EXPECT_NEAR(props.volume / test_case.volume, 1.0, 2e-3) << test_case.name;
    if (p.k == 0.0 && p.kx == 0.0) {
      EXPECT_LT((props.centroid - p.translation).norm(), 1e-6) << test_case.name;
    }
  }
}

std::string constructor_message(const SuperquadricParameters& p) {
  try {
    Superquadric sq(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Superquadric, ConstructorNamesOffendingValues) {
  SuperquadricParameters p;
  p.size.y() = -1.0;
  p.e1 = 0.05;
  p.kx = 1.5;
  const std::string message = constructor_message(p);
  EXPECT_NE(message.find("a2 = -1"), std::string::npos) << message;
  EXPECT_NE(message.find("e1 = 0.05"), std::string::npos) << message;
  EXPECT_NE(message.find("kx = 1.5"), std::string::npos) << message;
  SuperquadricParameters q;
  q.k = -2.0;
  EXPECT_NE(constructor_message(q).find("k = -2"), std::string::npos);
  SuperquadricParameters r;
  r.rotation(0, 0) = 2.0;
  EXPECT_NE(constructor_message(r).find("rotation"), std::string::npos);
  SuperquadricParameters mirror;
  mirror.rotation(2, 2) = -1.0;
  EXPECT_NE(constructor_message(mirror).find("det = -1"), std::string::npos);
  SuperquadricParameters nan;
  nan.e2 = NAN;
  EXPECT_NE(constructor_message(nan).find("e2 = nan"), std::string::npos);
  EXPECT_EQ(constructor_message(SuperquadricParameters{}), "");
  EXPECT_THROW(make_superquadric_mesh(Superquadric(), 1, 10), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
