#include "dds/part_models_convert.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace gbc::dds {
namespace {

TEST(EulerZyz, RoundTripsRandomRotationsAndGimbalCases) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  std::vector<Eigen::Matrix3d> rotations{Eigen::Matrix3d::Identity(),
                                         Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
                                         Eigen::Matrix3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))};
  for (int i = 0; i < 200; ++i) {
    rotations.push_back(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix());
  }
  for (const Eigen::Matrix3d& r : rotations) {
    const Eigen::Vector3d e = euler_zyz(r);
    EXPECT_GE(e(1), 0.0);
    EXPECT_LE(e(1), M_PI);
    EXPECT_LT((rotation_from_euler_zyz(e(0), e(1), e(2)) - r).norm(), 1e-12) << r;
  }
}

TEST(PartModelsConvert, SuperquadricSurvivesTheWire) {
  SuperquadricParameters p;
  p.size = {0.01, 0.02, 0.05};
  p.e1 = 0.3;
  p.e2 = 0.9;
  p.kx = 0.2;
  p.ky = -0.1;
  p.k = 4.0;
  p.alpha = 0.7;
  p.rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.translation = {0.1, -0.2, 0.3};
  SuperquadricFitResult fit;
  fit.superquadric = Superquadric(p);
  fit.points = 321;
  const gbc::msg::PartModel m = to_part_model(fit, 2);
  EXPECT_EQ(m.part_id(), 2);
  EXPECT_EQ(m.fit_status(), "ok");
  EXPECT_EQ(m.point_count(), 321u);
  const Superquadric back = superquadric_from(m.parameters());
  EXPECT_EQ(back.size(), p.size);
  EXPECT_EQ(back.k(), p.k);
  EXPECT_EQ(back.translation(), p.translation);
  EXPECT_LT((back.rotation() - p.rotation).norm(), 1e-12);
}

TEST(PartModelsConvert, RefusesParametersThatAreNoSuperquadric) {
  gbc::msg::SuperquadricParameters p;  // all zero: sizes 0
  EXPECT_THROW(superquadric_from(p), std::invalid_argument);
}

}  // namespace
}  // namespace gbc::dds
