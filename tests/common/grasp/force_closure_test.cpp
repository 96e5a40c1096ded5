// Soundness and agreement of the three force-closure tests: new (prop. 21), qhull, exact LP.
#include <gtest/gtest.h>

#include <random>

#include "grasp/contact_wrenches.h"
#include "grasp/hull_force_closure.h"
#include "grasp/new_force_closure.h"
#include "lp_force_closure.h"
#include "mesh/mass_properties.h"
#include "mesh/vertex_normals.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

struct Sphere {
  Eigen::MatrixXd positions;
  Eigen::MatrixXd normals;
  Eigen::Vector3d com;
  WrenchMatrix edges;
  WrenchMatrix normal;
  WrenchOptions options;
};

const Sphere& sphere() {
  static const Sphere s = [] {
    Sphere t;
    const TriangleMesh mesh = make_uv_sphere(0.05, 20, 40);
    t.positions = mesh.vertices();
    t.normals = compute_vertex_normals(mesh.vertices(), mesh.faces());
    t.com = compute_mass_properties(mesh.vertices(), mesh.faces()).centroid;
    t.options.torque_length = 0.05;
    candidate_wrenches(t.positions, t.normals, t.com, t.options, t.edges, t.normal);
    return t;
  }();
  return s;
}

TEST(HullForceClosureTest, FlatInputIsRankDeficientNotAQhullError) {
  WrenchMatrix w = WrenchMatrix::Random(6, 12);
  w.row(5).setZero();  // qhull would fail with QH6154
  const HullForceClosureResult r = hull_force_closure(w);
  EXPECT_EQ(r.status, HullForceClosureStatus::kRankDeficient);
  EXPECT_EQ(r.rank, 5);
  EXPECT_FALSE(r.force_closure);
}

TEST(HullForceClosureTest, CrossPolytopeHasKnownLargestBall) {
  WrenchMatrix w(6, 12);
  w << Eigen::Matrix<double, 6, 6>::Identity(), -Eigen::Matrix<double, 6, 6>::Identity();
  const HullForceClosureResult r = hull_force_closure(w);
  EXPECT_EQ(r.status, HullForceClosureStatus::kForceClosure);
  EXPECT_NEAR(r.quality, 1.0 / std::sqrt(6.0), 1e-9);  // facet x1+..+x6 = 1
  EXPECT_EQ(r.facets, 64);
  w.col(11) *= -1.0;  // all six have -e6 and +e6... now no -e6: origin on the boundary or out
  const HullForceClosureResult out = hull_force_closure(w);
  EXPECT_FALSE(out.force_closure);
  EXPECT_LE(out.quality, 1e-12);
}

TEST(LpForceClosureTest, AgreesOnTheCrossPolytope) {
  WrenchMatrix w(6, 12);
  w << Eigen::Matrix<double, 6, 6>::Identity(), -Eigen::Matrix<double, 6, 6>::Identity();
  EXPECT_TRUE(lp_force_closure(w).force_closure);
  EXPECT_NEAR(lp_force_closure(w).margin, 1.0 / 12.0, 1e-9);
  w.col(11) *= -1.0;
  EXPECT_FALSE(lp_force_closure(w).force_closure);
}

// Random 4-finger grasps on the thesis' 762-vertex sphere: whatever the new test accepts, the
// exact LP and qhull accept; qhull and LP agree.
TEST(NewForceClosureTest, NeverAcceptsWhatTheLpRejects) {
  const Sphere& s = sphere();
  std::mt19937_64 rng(21);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(s.positions.rows()) - 1);
  int accepted = 0;
  int classic = 0;
  int agree = 0;
  int total = 0;
  for (int draw = 0; draw < 60; ++draw) {
    const int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) continue;
    WrenchMatrix first(6, 9);
    first << s.edges.middleCols(3 * a, 3), s.edges.middleCols(3 * b, 3), s.edges.middleCols(3 * c, 3);
    NewForceClosureOptions options;
    options.nth_wrenches = NthFingerWrenches::kNormalAndEdges;
    const NewForceClosureTest test(first, options);
    for (int t = 0; t < 40; ++t) {
      const int d = pick(rng);
      if (d == a || d == b || d == c) continue;
      ++total;
      WrenchMatrix all(6, 12);
      all << first, s.edges.middleCols(3 * d, 3);
      const bool lp = lp_force_closure(all).force_closure;
      const bool hull = hull_force_closure(all).force_closure;
      WrenchMatrix gammas(6, 4);
      gammas << s.normal.col(d), s.edges.middleCols(3 * d, 3);
      const bool fresh = test.test(gammas).accepted;
      accepted += fresh;
      classic += hull;
      agree += hull == lp;
      if (fresh) {
        EXPECT_TRUE(lp) << "new accepted, LP rejected: " << a << " " << b << " " << c << " " << d;
        EXPECT_TRUE(hull);
      }
    }
  }
  EXPECT_GT(accepted, 10);        // the test is not vacuous
  EXPECT_GE(classic, accepted);   // and not more complete than the complete test
  EXPECT_GE(agree, total - total / 1000);
}

// The check that re-draws force-closure first fingers (redraw_closed_first) agrees with the exact
// LP on random 3-finger locations of the sphere, closed and not (9 wrenches: the positive
// dependency in pivot coordinates).
TEST(NewForceClosureTest, FirstFingersClosureAgreesWithTheLp) {
  const Sphere& s = sphere();
  std::mt19937_64 rng(23);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(s.positions.rows()) - 1);
  NewForceClosureTest test;
  int closed = 0, open = 0;
  for (int draw = 0; draw < 400; ++draw) {
    const int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) continue;
    WrenchMatrix first(6, 9);
    first << s.edges.middleCols(3 * a, 3), s.edges.middleCols(3 * b, 3), s.edges.middleCols(3 * c, 3);
    test.reset(first);
    if (!test.has_bases()) continue;
    const bool lp = lp_force_closure(first).force_closure;
    EXPECT_EQ(test.first_fingers_closure(), lp) << a << " " << b << " " << c;
    (lp ? closed : open) += 1;
  }
  EXPECT_GT(closed, 50);  // about a third of the draws on the sphere
  EXPECT_GT(open, 50);
}

// With four first fingers (a 5-finger grasp, 12 wrenches) the facet search decides it; it too
// agrees with the exact LP.
TEST(NewForceClosureTest, FirstFourFingersClosureByFacetsAgreesWithTheLp) {
  const Sphere& s = sphere();
  std::mt19937_64 rng(29);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(s.positions.rows()) - 1);
  NewForceClosureTest test;
  int closed = 0, open = 0;
  for (int draw = 0; draw < 300; ++draw) {
    const int a = pick(rng), b = pick(rng), c = pick(rng), d = pick(rng);
    if (a == b || a == c || a == d || b == c || b == d || c == d) continue;
    WrenchMatrix first(6, 12);
    first << s.edges.middleCols(3 * a, 3), s.edges.middleCols(3 * b, 3), s.edges.middleCols(3 * c, 3),
        s.edges.middleCols(3 * d, 3);
    test.reset(first);
    if (!test.has_bases()) continue;
    const bool lp = lp_force_closure(first).force_closure;
    EXPECT_EQ(test.first_fingers_closure(), lp) << a << " " << b << " " << c << " " << d;
    (lp ? closed : open) += 1;
  }
  EXPECT_GT(closed, 30);
  EXPECT_GT(open, 30);
}

}  // namespace
}  // namespace gbc
