// gbc's superquadric fitter and baseline B1: recovery of the seven shape classes, statuses.
#include "superquadric/fit_superquadric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "superquadric/fit_superquadric_solina.h"
#include "superquadric/superquadric_parameter_error.h"
#include "superquadric/superquadric_sampling.h"

namespace gbc {
namespace {

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

struct ShapeCase {
  const char* name;
  SuperquadricShape shape;
  SuperquadricParameters p;
};

SuperquadricParameters make(Eigen::Vector3d size, double e1, double e2, double kx, double ky, double k,
                            double alpha) {
  SuperquadricParameters p;
  p.size = size;
  p.e1 = e1;
  p.e2 = e2;
  p.kx = kx;
  p.ky = ky;
  p.k = k;
  p.alpha = alpha;
  return p;
}

// One representative of each class of thesis fig. 3.15 (exponents near the thesis' 0.1 / 1,
// sizes distinct so that the axis labelling is unique up to the handled symmetries).
std::vector<ShapeCase> seven_shapes() {
  return {
      {"cuboid", SuperquadricShape::kCuboid, make({0.6, 0.9, 1.4}, 0.2, 0.25, 0, 0, 0, 0)},
      {"ellipsoid", SuperquadricShape::kEllipsoid, make({0.7, 1.0, 1.5}, 1.0, 0.9, 0, 0, 0, 0)},
      {"cylinder", SuperquadricShape::kCylinder, make({0.5, 0.6, 1.6}, 0.2, 1.0, 0, 0, 0, 0)},
      {"tapered_cuboid", SuperquadricShape::kTaperedCuboid, make({0.6, 0.8, 1.5}, 0.25, 0.2, 0.5, -0.3, 0, 0)},
      {"tapered_cylinder", SuperquadricShape::kTaperedCylinder, make({0.6, 0.6, 1.4}, 0.2, 1.0, 0.4, 0.4, 0, 0)},
      {"bent_cuboid", SuperquadricShape::kBentCuboid, make({0.3, 0.4, 1.5}, 0.25, 0.25, 0, 0, 0.5, 0.7)},
      {"bent_cylinder", SuperquadricShape::kBentCylinder, make({0.3, 0.3, 1.6}, 0.2, 1.0, 0, 0, 0.55, -1.2)},
  };
}

class FitSevenShapes : public ::testing::TestWithParam<int> {};

TEST_P(FitSevenShapes, RecoversNoiselessSamplesInRandomPoses) {
  const ShapeCase c = seven_shapes()[static_cast<size_t>(GetParam())];
  std::mt19937 rng(100 + GetParam());
  for (int pose = 0; pose < 2; ++pose) {
    SuperquadricParameters p = c.p;
    p.rotation = random_rotation(rng);
    p.translation = Eigen::Vector3d(0.3, -1.2, 2.0) * (pose + 1);
    const Superquadric truth(p);
    ASSERT_EQ(classify_shape(truth), c.shape) << c.name;
    const Eigen::MatrixXd points = sample_superquadric_surface(truth, 1500, 7 + pose);
    const SuperquadricFitResult fit = fit_superquadric(points);
    ASSERT_EQ(fit.status, SuperquadricFitStatus::kOk);
    const SuperquadricParameterError e = superquadric_parameter_error(truth, fit.superquadric);
    EXPECT_LT(e.size, 0.01) << c.name << " pose " << pose;
    EXPECT_LT(e.e1, 0.02) << c.name << " pose " << pose;
    EXPECT_LT(e.e2, 0.02) << c.name << " pose " << pose;
    EXPECT_LT(e.taper, 0.02) << c.name << " pose " << pose;
    EXPECT_LT(e.bend_angle, 0.02) << c.name << " pose " << pose;
    EXPECT_EQ(fit.shape, c.shape) << c.name << " pose " << pose << " got " << to_string(fit.shape);
    EXPECT_LT(fit.residual, 1e-3) << c.name;
    EXPECT_TRUE(fit.converged || fit.residual < 1e-4) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(SevenClasses, FitSevenShapes, ::testing::Range(0, 7),
                         [](const ::testing::TestParamInfo<int>& param_info) {
                           return std::string(seven_shapes()[static_cast<size_t>(param_info.param)].name);
                         });

TEST(FitSuperquadric, RecoversTaperedCylinderUnderNoiseAndOutliers) {
  SuperquadricParameters p = make({0.5, 0.5, 1.5}, 0.2, 1.0, 0.5, 0.5, 0, 0);
  std::mt19937 rng(4);
  p.rotation = random_rotation(rng);
  const Superquadric truth(p);
  Eigen::MatrixXd points = sample_superquadric_surface(truth, 2000, 3);
  std::normal_distribution<double> noise(0.0, 0.01 * 1.5);
  std::uniform_real_distribution<double> box(-2.0, 2.0);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (i % 10 == 0) {
      points.row(i) << box(rng), box(rng), box(rng);  // 10 % outliers
    } else {
      for (int a = 0; a < 3; ++a) points(i, a) += noise(rng);
    }
  }
  const SuperquadricFitResult fit = fit_superquadric(points);
  ASSERT_EQ(fit.status, SuperquadricFitStatus::kOk);
  const SuperquadricParameterError e = superquadric_parameter_error(truth, fit.superquadric);
  EXPECT_LT(e.size, 0.05);
  EXPECT_LT(e.taper, 0.08);
  EXPECT_EQ(fit.shape, SuperquadricShape::kTaperedCylinder);
  EXPECT_GT(fit.inlier_fraction, 0.8);
  EXPECT_LT(fit.median_residual, 0.02);
}

TEST(FitSuperquadric, KeepsTheRigidModelWhenDeformationDoesNotPay) {
  SuperquadricParameters p = make({0.6, 0.9, 1.4}, 0.3, 0.6, 0, 0, 0, 0);
  const Superquadric truth(p);
  Eigen::MatrixXd points = sample_superquadric_surface(truth, 2000, 5);
  std::mt19937 rng(6);
  std::normal_distribution<double> noise(0.0, 0.01 * 1.4);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (int a = 0; a < 3; ++a) points(i, a) += noise(rng);
  }
  const SuperquadricFitResult fit = fit_superquadric(points);
  EXPECT_EQ(fit.model, SuperquadricModel::kRigid);
  EXPECT_EQ(fit.superquadric.k(), 0.0);
}

// The mug handle of shapes/named_objects.cpp: a C bent through gamma = k a3 = pi/2 on each side
// (a half turn in all). It used to run to the 2 rad bend-angle bound (a round-ended arc
// overshooting the flat caps); the circle start recovers it.
TEST(FitSuperquadric, RecoversTheMugHandleBentThroughAHalfTurn) {
  SuperquadricParameters p = make({0.006, 0.009, M_PI * 0.032 / 2.0}, 0.1, 1.0, 0, 0, 1.0 / 0.032, 0.0);
  p.translation = Eigen::Vector3d(0.066, 0.0, 0.05);
  p.rotation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Superquadric truth(p);
  const SuperquadricFitResult fit = fit_superquadric(sample_superquadric_surface(truth, 1246, 3));
  ASSERT_EQ(fit.status, SuperquadricFitStatus::kOk);
  EXPECT_EQ(fit.model, SuperquadricModel::kBent);
  EXPECT_NEAR(fit.superquadric.bend_angle(), M_PI / 2.0, 0.02);
  const SuperquadricParameterError e = superquadric_parameter_error(truth, fit.superquadric);
  EXPECT_LT(e.size, 0.01);
  EXPECT_LT(e.bend_angle, 0.02);
  EXPECT_LT(fit.residual, 1e-5);
}

// A thin stick cut open at both ends (a glass stem between foot and bowl: the tube without its
// caps) is matched as well by a long round-ended body lying across z as by a cylinder along z;
// symmetry_axis_tolerance makes the fit the generator's form, z along the stick, length in a3.
// Without it (< 0) the axis follows whichever start wins: 1 of these 12 poses along z.
TEST(FitSuperquadric, PutsZAlongAnOpenThinTube) {
  std::mt19937 rng(5);
  const int poses = 12;
  int along_without = 0;
  for (int pose = 0; pose < poses; ++pose) {
    SuperquadricParameters p = make({0.005, 0.005, 0.06}, 0.1, 1.0, 0, 0, 0, 0);
    p.rotation = random_rotation(rng);
    p.translation = Eigen::Vector3d(0.1, -0.2, 0.3);
    const Superquadric truth(p);
    const Eigen::MatrixXd all = sample_superquadric_surface(truth, 4000, 3 + pose);
    std::vector<Eigen::Index> tube;
    for (Eigen::Index i = 0; i < all.rows(); ++i) {
      if (std::abs(truth.world_to_canonical(all.row(i).transpose()).z()) < 0.8 * 0.06) tube.push_back(i);
    }
    Eigen::MatrixXd points(static_cast<Eigen::Index>(tube.size()), 3);
    for (size_t i = 0; i < tube.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = all.row(tube[i]);
    const SuperquadricFitResult fit = fit_superquadric(points);
    ASSERT_EQ(fit.status, SuperquadricFitStatus::kOk);
    EXPECT_GT(std::abs(fit.superquadric.rotation().col(2).dot(p.rotation.col(2))), 0.99) << "pose " << pose;
    EXPECT_EQ(fit.superquadric.size().maxCoeff(), fit.superquadric.size().z()) << "pose " << pose;
    EXPECT_LT(fit.superquadric.size().x(), 0.006) << "pose " << pose;
    EXPECT_LT(fit.superquadric.size().y(), 0.006) << "pose " << pose;
    SuperquadricFitOptions off;
    off.symmetry_axis_tolerance = -1.0;
    const SuperquadricFitResult free = fit_superquadric(points, off);
    if (std::abs(free.superquadric.rotation().col(2).dot(p.rotation.col(2))) > 0.99) ++along_without;
  }
  EXPECT_LT(along_without, poses);  // the case is one the preference decides
}

TEST(FitSuperquadric, EstimatesTheNoiseOfThePoints) {
  SuperquadricParameters p = make({0.6, 0.9, 1.4}, 0.6, 0.8, 0, 0, 0, 0);
  const Superquadric truth(p);
  Eigen::MatrixXd points = sample_superquadric_surface(truth, 2000, 5);
  EXPECT_LT(fit_superquadric(points).noise, 0.002);
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.014);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (int a = 0; a < 3; ++a) points(i, a) += noise(rng);
  }
  const double sigma = fit_superquadric(points).noise;
  EXPECT_GT(sigma, 0.5 * 0.014);
  EXPECT_LT(sigma, 2.0 * 0.014);
}

TEST(FitSuperquadric, StatusesForTooFewAndDegeneratePoints) {
  const Eigen::MatrixXd few = sample_superquadric_surface(Superquadric(), 14, 1);
  EXPECT_EQ(fit_superquadric(few).status, SuperquadricFitStatus::kTooFewPoints);
  EXPECT_EQ(fit_superquadric_solina(few).status, SuperquadricFitStatus::kTooFewPoints);
  Eigen::MatrixXd line(50, 3), plane(50, 3);
  for (int i = 0; i < 50; ++i) {
    line.row(i) << 0.1 * i, 0.2 * i + 1.0, -0.05 * i;
    plane.row(i) << std::cos(i), std::sin(i) * 2.0, 0.0;
  }
  const SuperquadricFitResult l = fit_superquadric(line);
  EXPECT_EQ(l.status, SuperquadricFitStatus::kCollinearPoints);
  EXPECT_FALSE(l.message.empty());
  EXPECT_EQ(fit_superquadric(plane).status, SuperquadricFitStatus::kCoplanarPoints);
  EXPECT_EQ(fit_superquadric_solina(plane).status, SuperquadricFitStatus::kCoplanarPoints);
  Eigen::MatrixXd bad = sample_superquadric_surface(Superquadric(), 40, 1);
  bad(3, 1) = std::nan("");
  EXPECT_THROW(fit_superquadric(bad), std::invalid_argument);
  EXPECT_THROW(fit_superquadric(Eigen::MatrixXd::Zero(20, 2)), std::invalid_argument);
}

TEST(FitSuperquadricSolina, FitsAnEllipsoidAndReportsItsModel) {
  SuperquadricParameters p = make({0.7, 1.0, 1.5}, 1.0, 1.0, 0, 0, 0, 0);
  p.translation = Eigen::Vector3d(1, 2, 3);
  const Superquadric truth(p);
  const SuperquadricFitResult fit = fit_superquadric_solina(sample_superquadric_surface(truth, 1000, 2));
  ASSERT_EQ(fit.status, SuperquadricFitStatus::kOk);
  EXPECT_LT(fit.residual, 1e-3);
  EXPECT_EQ(fit.starts, 1);
}

TEST(SuperquadricParameterError, IsZeroForEquivalentRepresentations) {
  SuperquadricParameters p = make({0.6, 0.9, 1.4}, 0.3, 0.6, 0.2, -0.1, 0, 0);
  SuperquadricParameters q = p;
  std::swap(q.size.x(), q.size.y());
  std::swap(q.kx, q.ky);
  q.kx = -q.kx;
  q.ky = -q.ky;
  const SuperquadricParameterError e = superquadric_parameter_error(Superquadric(p), Superquadric(q));
  EXPECT_EQ(e.size, 0.0);
  EXPECT_EQ(e.taper, 0.0);
}

}  // namespace
}  // namespace gbc
