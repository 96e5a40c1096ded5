// Part code (thesis 3.6.1): scale and pose invariance, canonical form.
#include "classify/part_code.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace gbc {
namespace {

SuperquadricParameters part(double a1, double a2, double a3, double e1, double e2) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(a1, a2, a3);
  p.e1 = e1;
  p.e2 = e2;
  return p;
}

std::vector<Superquadric> mug_like() {
  SuperquadricParameters body = part(0.04, 0.04, 0.05, 0.1, 1.0);
  SuperquadricParameters handle = part(0.006, 0.009, 0.05, 0.1, 1.0);
  handle.k = 1.0 / 0.032;
  handle.kx = 0.2;
  handle.ky = -0.1;
  handle.translation = Eigen::Vector3d(0.06, 0.0, 0.05);
  return {Superquadric(body), Superquadric(handle)};
}

TEST(PartCode, FieldsAndNormalisation) {
  const Eigen::MatrixXd c = code_parts(mug_like());
  ASSERT_EQ(c.rows(), 8);
  ASSERT_EQ(c.cols(), 2);
  EXPECT_DOUBLE_EQ(c.block(kCodeA1, 0, 3, 2).maxCoeff(), 1.0);  // largest size of the object is 1
  EXPECT_DOUBLE_EQ(c(kCodeA3, 0), 1.0);                          // the body's half-height 0.05
  EXPECT_DOUBLE_EQ(c(kCodeA1, 0), 0.8);
  // Handle: a1 >= a2 after the swap (0.009 > 0.006), kx and ky swapped with them, |k|.
  EXPECT_DOUBLE_EQ(c(kCodeA1, 1), 0.009 / 0.05);
  EXPECT_DOUBLE_EQ(c(kCodeA2, 1), 0.006 / 0.05);
  EXPECT_DOUBLE_EQ(c(kCodeKx, 1), 0.1);
  EXPECT_DOUBLE_EQ(c(kCodeKy, 1), 0.2);
  EXPECT_NEAR(c(kCodeGamma, 1), 0.05 / 0.032, 1e-12);
  EXPECT_DOUBLE_EQ(c(kCodeE1, 1), 0.1);
}

TEST(PartCode, ScaleInvariant) {
  std::vector<Superquadric> parts = mug_like(), scaled;
  for (const Superquadric& q : parts) {
    SuperquadricParameters p = q.parameters();
    p.size *= 7.5;
    p.translation *= 7.5;
    p.k /= 7.5;  // the same shape, 7.5 times larger
    scaled.emplace_back(p);
  }
  EXPECT_LT((code_parts(parts) - code_parts(scaled)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PartCode, PoseInvariant) {
  std::vector<Superquadric> parts = mug_like(), moved;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (const Superquadric& q : parts) {
    SuperquadricParameters p = q.parameters();
    p.rotation = r * p.rotation;
    p.translation = r * p.translation + Eigen::Vector3d(1.0, -2.0, 0.5);
    moved.emplace_back(p);
  }
  EXPECT_LT((code_parts(parts) - code_parts(moved)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PartCode, EquivalentParametrisationsGiveTheSameCode) {
  // The same tapered cylinder described with x and y swapped and z turned over.
  SuperquadricParameters a = part(0.02, 0.01, 0.05, 0.1, 1.0);
  a.kx = 0.3;
  a.ky = 0.1;
  SuperquadricParameters b = part(0.01, 0.02, 0.05, 0.1, 1.0);
  b.kx = -0.1;
  b.ky = -0.3;
  EXPECT_LT((code_parts({Superquadric(a)}) - code_parts({Superquadric(b)})).cwiseAbs().maxCoeff(), 1e-12);
  // A rigid box has no distinguished axis: sizes sorted.
  const Eigen::MatrixXd box = code_parts({Superquadric(part(0.01, 0.03, 0.02, 0.1, 0.1))});
  EXPECT_DOUBLE_EQ(box(kCodeA1, 0), 1.0);
  EXPECT_DOUBLE_EQ(box(kCodeA2, 0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(box(kCodeA3, 0), 1.0 / 3.0);
  // e2 > 1: its dual e2' = 2 - e2.
  const Eigen::MatrixXd dual = code_parts({Superquadric(part(0.02, 0.02, 0.05, 0.1, 1.9))});
  EXPECT_NEAR(dual(kCodeE2, 0), 0.1, 1e-12);
}

TEST(PartCode, ARigidPartHasItsOddSizeOnZ) {
  // An elongated ellipsoid codes its length as a3 whichever local axis the fitter laid along
  // it, like a tapered bowl or handle whose z the fitter puts on the symmetry axis.
  const Eigen::MatrixXd along_x = code_parts({Superquadric(part(0.05, 0.01, 0.012, 1.0, 1.0))});
  const Eigen::MatrixXd along_z = code_parts({Superquadric(part(0.012, 0.01, 0.05, 1.0, 1.0))});
  EXPECT_LT((along_x - along_z).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(along_x(kCodeA3, 0), 1.0);
  EXPECT_DOUBLE_EQ(along_x(kCodeA1, 0), 0.24);
  EXPECT_DOUBLE_EQ(along_x(kCodeA2, 0), 0.2);
  // A flat one codes its thickness as a3.
  const Eigen::MatrixXd flat = code_parts({Superquadric(part(0.005, 0.035, 0.03, 1.0, 1.0))});
  EXPECT_DOUBLE_EQ(flat(kCodeA1, 0), 1.0);
  EXPECT_DOUBLE_EQ(flat(kCodeA2, 0), 0.03 / 0.035);
  EXPECT_DOUBLE_EQ(flat(kCodeA3, 0), 0.005 / 0.035);
  // A slight taper (rigid: <= 0.15) along the length stays; along an axis that is not the
  // coded z it has no place in the code.
  SuperquadricParameters tapered = part(0.012, 0.01, 0.05, 1.0, 1.0);
  tapered.kx = tapered.ky = 0.1;
  EXPECT_DOUBLE_EQ(code_parts({Superquadric(tapered)})(kCodeKx, 0), 0.1);
  tapered.size = Eigen::Vector3d(0.05, 0.01, 0.012);
  EXPECT_EQ(code_parts({Superquadric(tapered)})(kCodeKx, 0), 0.0);
  EXPECT_EQ(code_parts({Superquadric(tapered)})(kCodeKy, 0), 0.0);
}

TEST(PartCode, PairCodeStacksFirstThenSecond) {
  const Eigen::MatrixXd c = code_parts(mug_like());
  const PairCode p = pair_code(c.col(1), c.col(0));
  EXPECT_EQ(p.head<8>(), c.col(1));
  EXPECT_EQ(p.tail<8>(), c.col(0));
}

TEST(PartCode, NoPartsThrows) { EXPECT_THROW(code_parts({}), std::invalid_argument); }

}  // namespace
}  // namespace gbc
