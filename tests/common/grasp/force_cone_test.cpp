#include "grasp/force_cone.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_fixture_shapes.h"
#include "grasp/grasp_candidates.h"
#include "grasp/grasp_random.h"
#include "grasp/new_force_closure.h"

namespace gbc {
namespace {

using Forces = Eigen::Matrix<double, 3, Eigen::Dynamic>;

using Shape = ContactFixtureShape;

// Reference: x is outside cone(G) iff some plane through two generators has every generator on
// one side and x strictly on the other (the facets of a pointed cone in R^3 are such planes).
bool outside_by_facets(const Forces& g, const Eigen::Vector3d& x) {
  const Eigen::Index k = g.cols();
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = i + 1; j < k; ++j) {
      const Eigen::Vector3d c = g.col(i).cross(g.col(j));
      if (c.norm() < 1e-12) continue;
      int above = 0, below = 0;
      for (Eigen::Index l = 0; l < k; ++l) {
        const double d = c.dot(g.col(l));
        above += d > 1e-12;
        below += d < -1e-12;
      }
      if ((above > 0) == (below > 0)) continue;  // generators on both sides, or all in the plane
      if ((above > 0 ? 1.0 : -1.0) * c.dot(x) < -1e-12 * c.norm() * x.norm()) return true;
    }
  }
  return false;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ForceCone, ExcludesThePointsOutsideTheOctant) {
  const Forces axes = Eigen::Matrix3d::Identity();
  const ForceCone cone(axes);
  EXPECT_TRUE(cone.pointed());
  EXPECT_FALSE(cone.excludes(Eigen::Vector3d(1, 1, 1)));
  EXPECT_FALSE(cone.excludes(Eigen::Vector3d(1, 2, 0.5)));
  EXPECT_FALSE(cone.excludes(Eigen::Vector3d(1, 0, 0)));    // a generator's ray
  EXPECT_FALSE(cone.excludes(Eigen::Vector3d(1, 1, 0)));    // on a facet: never excluded
  EXPECT_TRUE(cone.excludes(Eigen::Vector3d(1, 1, -0.01)));
  EXPECT_TRUE(cone.excludes(Eigen::Vector3d(-1, 0.1, 0.1)));
  EXPECT_TRUE(cone.excludes(Eigen::Vector3d(-1, -1, -1)));
  EXPECT_FALSE(cone.excludes(Eigen::Vector3d::Zero()));
  // The same with the axis given: the cap centre of the three generators.
  const ForceCone with_axis(axes, smallest_cap_axis(axes));
  EXPECT_TRUE(with_axis.excludes(Eigen::Vector3d(1, 1, -0.01)));
  EXPECT_FALSE(with_axis.excludes(Eigen::Vector3d(1, 1, 1)));
}

TEST(ForceCone, PositivelySpanningForcesExcludeNothing) {
  Forces both(3, 6);
  both << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  const ForceCone cone(both, Eigen::Vector3d(1, 1, 1));
  EXPECT_FALSE(cone.pointed());
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(0.3, -2, 1)}) {
    EXPECT_FALSE(cone.excludes(x));
  }
}

TEST(ForceCone, AnAxisWithAGeneratorBehindItDecidesNothing) {
  Forces g(3, 2);
  g << 1, 0, 0, 1, 0, 0;
  const ForceCone cone(g, Eigen::Vector3d(1, -1, 0));  // (0, 1, 0) lies behind it
  EXPECT_FALSE(cone.pointed());
  EXPECT_FALSE(cone.excludes(Eigen::Vector3d(-1, -1, 0)));
}

TEST(ForceCone, RejectsEmptyZeroAndNonFiniteInput) {
  EXPECT_EQ(message_of([] { ForceCone cone{Forces(3, 0)}; }), "ForceCone: no force directions");
  Forces g = Eigen::Matrix3d::Identity();
  g.col(1).setZero();
  EXPECT_NE(message_of([&] { ForceCone cone{g}; }).find("force direction 1 is zero or not finite"), std::string::npos);
  g.col(1) << 0, NAN, 0;
  EXPECT_NE(message_of([&] { ForceCone cone{g}; }).find("force direction 1"), std::string::npos);
  EXPECT_EQ(message_of([] { ForceCone cone{Forces(Eigen::Matrix3d::Identity()), Eigen::Vector3d(INFINITY, 0, 0)}; }),
            "ForceCone: the axis is not finite");
}

TEST(SmallestCapAxis, IsTheCentreOfTheCapThroughTheFarthestDirections) {
  // Three directions at 30 degrees from z, evenly around it: the circumscribed cap's centre is z.
  Forces three(3, 3);
  for (int i = 0; i < 3; ++i) {
    const double phi = 2.0 * M_PI * i / 3.0, t = M_PI / 6.0;
    three.col(i) << std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi), std::cos(t);
  }
  EXPECT_LT((smallest_cap_axis(three) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // A third direction inside the cap of the other two: the pair's midpoint.
  three.col(0) = Eigen::Vector3d(1, 0, 1).normalized();
  three.col(1) = Eigen::Vector3d(-1, 0, 1).normalized();
  three.col(2) = Eigen::Vector3d(0.1, 0.1, 1).normalized();
  EXPECT_LT((smallest_cap_axis(three) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // One direction: itself; two opposite, or three spread over more than a hemisphere: none.
  EXPECT_LT((smallest_cap_axis(Forces(Eigen::Vector3d(0, 2, 0))) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  Forces opposite(3, 2);
  opposite << 1, -1, 0, 0, 0, 0;
  EXPECT_EQ(smallest_cap_axis(opposite), Eigen::Vector3d::Zero());
  three.col(0) = Eigen::Vector3d(1, 0, 0);  // on one great circle: only a closed hemisphere holds them
  three.col(1) = Eigen::Vector3d(-0.5, std::sqrt(0.75), 0);
  three.col(2) = Eigen::Vector3d(-0.5, -std::sqrt(0.75), 0);
  EXPECT_EQ(smallest_cap_axis(three), Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) three(2, i) = -0.1;  // tilted below the equator: the cap around -z
  for (int i = 0; i < 3; ++i) three.col(i).normalize();
  EXPECT_LT((smallest_cap_axis(three) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  Forces tetrahedron(3, 4);
  tetrahedron << 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1, 1;
  for (int i = 0; i < 4; ++i) tetrahedron.col(i).normalize();
  EXPECT_EQ(smallest_cap_axis(tetrahedron), Eigen::Vector3d::Zero());
  // Four directions (a 5-finger hand's first fingers) go through the same search.
  Forces four(3, 4);
  four << 1, -1, 0, 0, 0, 0, 1, -1, 1, 1, 1, 1;
  for (int i = 0; i < 4; ++i) four.col(i).normalize();
  EXPECT_LT((smallest_cap_axis(four) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

// On random first fingers of every fixture shape: the screen excludes only force parts the
// facet reference puts outside, never an nth finger the new test (every basis) accepts, and on
// the sphere most of what the reference excludes.
TEST(ForceCone, ExcludesOnlyWhatNoBasisCanProve) {
  WrenchOptions w;
  w.mu = 0.5;
  for (const Shape& s : contact_fixture_shapes()) {
    w.torque_length = 0.05;
    const GraspCandidates candidates(s.positions, s.normals, s.com, w);
    const WrenchMatrix& edges = candidates.edge_wrenches();
    GraspRandom rng(11);
    NewForceClosureTest test;
    ForceCone cone;
    WrenchMatrix first(6, 9);
    Eigen::Matrix3Xd inward(3, 3);
    int excluded = 0, outside = 0, tried = 0;
    const auto count = static_cast<std::uint64_t>(candidates.size());
    for (int t = 0; t < 6000; ++t) {
      const int f[4] = {static_cast<int>(rng.index(count)), static_cast<int>(rng.index(count)),
                        static_cast<int>(rng.index(count)), static_cast<int>(rng.index(count))};
      if (f[0] == f[1] || f[0] == f[2] || f[1] == f[2] || f[3] == f[0] || f[3] == f[1] || f[3] == f[2]) continue;
      for (int k = 0; k < 3; ++k) {
        first.middleCols(3 * k, 3) = edges.middleCols(3 * f[k], 3);
        inward.col(k) = -candidates.normals().row(f[k]).transpose();
      }
      cone.reset(first.topRows(3), smallest_cap_axis(inward));
      const Wrench gamma = candidates.normal_wrenches().col(f[3]);
      const Eigen::Vector3d x = -gamma.head<3>();
      const bool excludes = cone.excludes(x);
      const bool reference = outside_by_facets(first.topRows(3), x);
      ++tried;
      excluded += excludes;
      outside += reference;
      EXPECT_FALSE(excludes && !reference) << s.name << " draw " << t;
      test.reset(first);
      if (excludes && test.has_bases()) {
        EXPECT_FALSE(test.test(gamma).accepted) << s.name << " draw " << t;
      }
      if (test.has_bases() && test.first_fingers_closure()) {
        EXPECT_FALSE(cone.pointed()) << s.name << " draw " << t;
      }
    }
    EXPECT_GT(tried, 5000) << s.name;
    EXPECT_GT(outside, 0) << s.name;
    if (s.name == "sphere") {
      EXPECT_GT(excluded, 0.8 * outside) << "the screen decides " << excluded << " of the " << outside
                                         << " force parts outside the cone";
    }
  }
}

}  // namespace
}  // namespace gbc
