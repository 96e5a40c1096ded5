#include "grasp/grasp_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "grasp/force_closure_certificate.h"
#include "grasp/grasp_candidates.h"
#include "grasp/grasp_random.h"
#include "grasp/hull_force_closure.h"
#include "mesh/mass_properties.h"
#include "mesh/vertex_normals.h"
#include "shapes/named_objects.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

struct Candidates {
  Eigen::MatrixXd positions;
  Eigen::MatrixXd normals;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double length = 0.0;
};

Candidates sphere_candidates() {
  const TriangleMesh sphere = make_uv_sphere(0.05, 20, 40);
  Candidates c;
  c.positions = sphere.vertices();
  c.normals = compute_vertex_normals(sphere.vertices(), sphere.faces());
  c.com = compute_mass_properties(sphere.vertices(), sphere.faces()).centroid;
  c.length = 0.05;
  return c;
}

const SyntheticObject& mug() {
  static const SyntheticObject object = [] {
    SyntheticObjectOptions o;
    o.target_vertices = 3000;
    return make_named_object("mug", o);
  }();
  return object;
}

Candidates mug_handle_candidates() {
  const SyntheticObject& object = mug();
  const Eigen::MatrixXd& v = object.mesh.vertices();
  const Eigen::MatrixXd n = compute_vertex_normals(v, object.mesh.faces());
  Candidates c;
  int count = 0;
  for (Eigen::Index i = 0; i < v.rows(); ++i) count += object.vertex_labels(i) == 1;
  c.positions.resize(count, 3);
  c.normals.resize(count, 3);
  int k = 0;
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    if (object.vertex_labels(i) != 1) continue;
    c.positions.row(k) = v.row(i);
    c.normals.row(k++) = n.row(i);
  }
  c.com = compute_mass_properties(v, object.mesh.faces()).centroid;
  c.length = characteristic_length(v, c.com);
  return c;
}

TEST(GraspRandomTest, DrawsAreInRangeAndReproducible) {
  GraspRandom a(42);
  GraspRandom b(42);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    const std::uint64_t k = a.index(7);
    EXPECT_EQ(k, b.index(7));
    EXPECT_LT(k, 7u);
  }
}

// xoshiro256** seeded by splitmix64, bit for bit: values from an independent implementation of
// the published algorithms (Python integers), so a platform or compiler change cannot alter grasps.
TEST(GraspRandomTest, MatchesTheReferenceGenerator) {
  GraspRandom zero(0);
  EXPECT_EQ(zero.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next(), 0x1a5f849d4933e6e0ULL);
  GraspRandom answer(42);
  EXPECT_EQ(answer.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(answer.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(answer.next(), 0xae17533239e499a1ULL);
}

TEST(GraspPlannerTest, SameSeedSameGrasp) {
  const Candidates c = sphere_candidates();
  GraspPlannerOptions o;
  o.wrenches.torque_length = c.length;
  o.seed = 11;
  const GraspPlanResult a = plan_grasp(c.positions, c.normals, c.com, o);
  const GraspPlanResult b = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(a.status, GraspStatus::kForceClosure) << a.why;
  EXPECT_EQ(a.candidate_indices, b.candidate_indices);
  EXPECT_EQ(a.nth_tests, b.nth_tests);
  EXPECT_EQ(a.first_draws, b.first_draws);
  EXPECT_GT(a.ferrari_canny, 0.0);  // force closure by the complete test too
  o.seed = 12;
  const GraspPlanResult d = plan_grasp(c.positions, c.normals, c.com, o);
  EXPECT_NE(a.candidate_indices, d.candidate_indices);
}

TEST(GraspPlannerTest, ClassicMethodAndThresholdAlsoFindGrasps) {
  const Candidates c = sphere_candidates();
  GraspPlannerOptions o;
  o.wrenches.torque_length = c.length;
  o.method = ForceClosureMethod::kClassic;
  const GraspPlanResult classic = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(classic.status, GraspStatus::kForceClosure) << classic.why;
  EXPECT_FALSE(classic.has_certificate);
  EXPECT_GT(classic.ferrari_canny, 0.0);
  o.method = ForceClosureMethod::kNew;
  o.quality_threshold = 0.05;
  o.alpha = 0.0;  // algorithm 4.4: up to nmax nth fingers per draw
  o.nmax = 50;
  const GraspPlanResult strict = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(strict.status, GraspStatus::kForceClosure) << strict.why;
  EXPECT_GE(strict.basis_quality, 0.05);
}

// The closed form only spares the elimination: with it the planner rejects exactly the draws the
// elimination rejects, so every seed finds the same grasp after the same draws, for both methods,
// at every threshold and on both fixture handles.
TEST(GraspPlannerTest, ClosedFormQualityRejectsTheDrawsTheEliminationRejects) {
  for (const Candidates& c : {sphere_candidates(), mug_handle_candidates()}) {
    for (const ForceClosureMethod method : {ForceClosureMethod::kNew, ForceClosureMethod::kClassic}) {
      for (const double threshold : {0.02, 0.1, 0.3}) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
          GraspPlannerOptions o;
          o.wrenches.torque_length = c.length;
          o.method = method;
          o.quality_threshold = threshold;
          o.quality_quantile = 0.0;
          o.alpha = 1.0;
          o.seed = seed;
          o.max_first_draws = 20000;  // the mug handle has few locations above 0.3
          o.time_budget_ms = 0.0;
          // The screen sets the bases up after the nth finger is drawn, so a draw the elimination
          // rejects would take its random numbers in one run and not in the other.
          o.force_cone_screen = false;
          const GraspPlanResult fast = plan_grasp(c.positions, c.normals, c.com, o);
          o.closed_form_quality = false;
          const GraspPlanResult slow = plan_grasp(c.positions, c.normals, c.com, o);
          const std::string where = "threshold " + std::to_string(threshold) + " seed " + std::to_string(seed);
          EXPECT_EQ(fast.status, slow.status) << where;
          EXPECT_EQ(fast.candidate_indices, slow.candidate_indices) << where;
          EXPECT_EQ(fast.first_draws, slow.first_draws) << where;
          // Aligned draws below the threshold: the closed form asks the threshold first.
          EXPECT_EQ(fast.rejected_threshold + fast.rejected_geometry, slow.rejected_threshold + slow.rejected_geometry) << where;
          EXPECT_GE(fast.rejected_threshold, slow.rejected_threshold) << where;
          EXPECT_EQ(fast.nth_tests, slow.nth_tests) << where;
          EXPECT_EQ(fast.basis_quality, slow.basis_quality) << where;
          if (fast.status == GraspStatus::kForceClosure) {
            EXPECT_GE(fast.basis_quality, threshold) << where;
          }
        }
      }
    }
  }
}

// The force-cone screen rejects nth fingers whose force the first fingers cannot balance before
// the 6-D test and sets the bases up only for one that passes: a necessary condition of prop. 21,
// so a draw of n-1 fingers yields a grasp exactly as often as without it. Over 600 seeds the draws
// per grasp agree within 10 % (each is geometric with mean ~15: the means' standard error is
// ~4 %), every grasp is certified, and the screen decides a third or more of the nth tests.
TEST(GraspPlannerTest, ForceConeScreenSparesTestsNotGrasps) {
  for (const Candidates& c : {sphere_candidates(), mug_handle_candidates()}) {
    GraspPlannerOptions o;
    o.wrenches.torque_length = c.length;
    o.quality_quantile = 0.0;
    o.alpha = 1.0;
    o.compute_quality = false;
    o.time_budget_ms = 0.0;
    const GraspCandidates candidates(c.positions, c.normals, c.com, o.wrenches);
    double draws[2] = {0.0, 0.0};
    std::int64_t tests = 0, screened = 0;
    for (int screen = 0; screen < 2; ++screen) {
      o.force_cone_screen = screen == 1;
      for (std::uint64_t seed = 1; seed <= 600; ++seed) {
        o.seed = seed;
        const GraspPlanResult r = plan_grasp(candidates, o);
        ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
        draws[screen] += static_cast<double>(r.first_draws - r.rejected_geometry);
        if (screen == 1) {
          tests += r.nth_tests;
          screened += r.rejected_nth_forces;
          const CertificateCheck check = verify_certificate(r.contacts, c.com, o.wrenches, r.certificate);
          ASSERT_TRUE(check.valid) << "seed " << seed << ": " << check.reason;
        } else {
          EXPECT_EQ(r.rejected_nth_forces, 0);
        }
      }
    }
    EXPECT_NEAR(draws[1] / draws[0], 1.0, 0.1) << "draws per grasp with / without the screen";
    EXPECT_GT(static_cast<double>(screened), 0.33 * static_cast<double>(tests)) << screened << " of " << tests;
  }
}

// quality_quantile picks the threshold from the object, as 5.2.1 picks Th4: the chosen value
// leaves about that share of random non-aligned first fingers below it, the search then applies
// it exactly as an explicit quality_threshold (its own draws are untouched by the sampling), and
// a larger explicit threshold wins.
TEST(GraspPlannerTest, QualityQuantileIsTheThresholdBelowThatShareOfDraws) {
  const Candidates c = sphere_candidates();
  GraspPlannerOptions o;
  o.wrenches.torque_length = c.length;
  o.quality_quantile = 0.9;
  o.seed = 3;
  const GraspPlanResult r = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
  ASSERT_GT(r.quality_threshold, 0.0);
  EXPECT_GE(r.basis_quality, r.quality_threshold);
  // The share of random non-aligned draws below it, by the closed form on another stream.
  const GraspCandidates candidates(c.positions, c.normals, c.com, o.wrenches);
  GraspRandom rng(99);
  int drawn = 0, below = 0;
  Eigen::MatrixXd points(3, 3);
  while (drawn < 20000) {
    int f[3];
    for (int& x : f) x = static_cast<int>(rng.index(static_cast<std::uint64_t>(candidates.size())));
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    for (int k = 0; k < 3; ++k) points.row(k) = c.positions.row(f[k]);
    if (!non_aligned(points, o.alignment_tolerance)) continue;
    ++drawn;
    below += candidates.three_finger_volumes()->max_volume(f[0], f[1], f[2]) < r.quality_threshold;
  }
  const double share = static_cast<double>(below) / drawn;
  std::printf("0.9 quantile of 200 sampled draws: %.4f; %.1f %% of 20000 other draws below it\n", r.quality_threshold,
              100 * share);
  EXPECT_GT(share, 0.8);
  EXPECT_LT(share, 0.97);
  // The same search as with that threshold given explicitly.
  GraspPlannerOptions fixed = o;
  fixed.quality_quantile = 0.0;
  fixed.quality_threshold = r.quality_threshold;
  const GraspPlanResult same = plan_grasp(c.positions, c.normals, c.com, fixed);
  EXPECT_EQ(same.candidate_indices, r.candidate_indices);
  EXPECT_EQ(same.first_draws, r.first_draws);
  EXPECT_EQ(same.quality_threshold, r.quality_threshold);
  // A larger explicit threshold wins; 0 leaves the explicit one.
  GraspPlannerOptions stricter = o;
  stricter.quality_threshold = 1.5 * r.quality_threshold;
  EXPECT_EQ(plan_grasp(c.positions, c.normals, c.com, stricter).quality_threshold, stricter.quality_threshold);
  GraspPlannerOptions off = o;
  off.quality_quantile = 0.0;
  EXPECT_EQ(plan_grasp(c.positions, c.normals, c.com, off).quality_threshold, 0.0);
}

// Without the closed form (four cone edges; eq. 4.29's measure) the quantile comes from the
// elimination, in the same measure as the search.
TEST(GraspPlannerTest, QualityQuantileWorksForEveryMeasureAndEdgeCount) {
  const Candidates c = sphere_candidates();
  for (const int edges : {3, 4}) {
    for (const BasisQuality measure : {BasisQuality::kNormalisedVolume, BasisQuality::kSimplexVolume}) {
      GraspPlannerOptions o;
      o.wrenches.torque_length = c.length;
      o.wrenches.edges = edges;
      o.new_test.basis.measure = measure;
      o.quality_quantile = 0.75;
      o.quantile_samples = 100;
      const GraspPlanResult r = plan_grasp(c.positions, c.normals, c.com, o);
      ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
      EXPECT_GT(r.quality_threshold, 0.0) << edges;
      EXPECT_GE(r.basis_quality, r.quality_threshold) << edges;
    }
  }
}

// Table 5.7: first fingers above Th4 give better grasps. On the mug's handle the mean
// Ferrari-Canny quality over 30 seeds rises with the 0.9 quantile.
TEST(GraspPlannerTest, QualityQuantileRaisesTheMeanGraspQuality) {
  const Candidates c = mug_handle_candidates();
  double plain = 0.0, thresholded = 0.0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    GraspPlannerOptions o;
    o.wrenches.torque_length = c.length;
    o.quality_quantile = 0.0;
    o.seed = seed;
    const GraspPlanResult a = plan_grasp(c.positions, c.normals, c.com, o);
    o.quality_quantile = 0.9;
    const GraspPlanResult b = plan_grasp(c.positions, c.normals, c.com, o);
    ASSERT_EQ(a.status, GraspStatus::kForceClosure) << a.why;
    ASSERT_EQ(b.status, GraspStatus::kForceClosure) << b.why;
    plain += a.ferrari_canny;
    thresholded += b.ferrari_canny;
  }
  std::printf("mean Ferrari-Canny over 30 seeds: %.5f without a threshold, %.5f at the 0.9 quantile\n", plain / 30,
              thresholded / 30);
  EXPECT_GT(thresholded, 1.1 * plain);
}

TEST(GraspPlannerTest, BestOfKIsAtLeastAsGoodAsTheFirst) {
  const Candidates c = sphere_candidates();
  GraspPlannerOptions o;
  o.wrenches.torque_length = c.length;
  o.seed = 5;
  const GraspPlanResult first = plan_grasp(c.positions, c.normals, c.com, o);
  o.best_of = 10;
  const GraspPlanResult best = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(best.status, GraspStatus::kForceClosure);
  EXPECT_EQ(best.grasps_found, 10);
  EXPECT_GE(best.ferrari_canny, first.ferrari_canny);
}

TEST(GraspPlannerTest, MugHandleGivesACertifiedSpacedGraspOnTheHandle) {
  const Candidates c = mug_handle_candidates();
  ASSERT_GT(c.positions.rows(), 50);
  GraspPlannerOptions o;
  o.wrenches.torque_length = c.length;
  o.min_spacing = 0.01;  // 10 mm fingertips
  o.part = 1;
  o.new_test.nth_wrenches = NthFingerWrenches::kNormalAndEdges;
  const GraspPlanResult r = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
  ASSERT_EQ(r.contacts.size(), 4u);
  for (std::size_t i = 0; i < r.contacts.size(); ++i) {
    EXPECT_EQ(r.contacts[i].part(), 1);
    for (std::size_t j = i + 1; j < r.contacts.size(); ++j) {
      EXPECT_GE((r.contacts[i].position() - r.contacts[j].position()).norm(), 0.01);
    }
  }
  const CertificateCheck check = verify_certificate(r.contacts, c.com, o.wrenches, r.certificate);
  EXPECT_TRUE(check.valid) << check.reason;
  EXPECT_GT(r.ferrari_canny, 0.0);
}

// A 1 cm sphere in metres without a torque length: torques are ~5e-3 of the forces and the plain
// Hadamard ratio of the certificate's basis falls below the 1e-6 rank threshold, which an absolute
// threshold would have refused for every basis. The rank test is relative, so the planner finds a
// certified grasp, and the same one as on the sphere in millimetres (acceptance is unit-free).
TEST(GraspPlannerTest, SmallObjectInMetresWithoutTorqueScaleStillPlans) {
  const TriangleMesh small = make_uv_sphere(0.01, 20, 40);
  const Eigen::MatrixXd normals = compute_vertex_normals(small.vertices(), small.faces());
  GraspPlannerOptions o;
  o.seed = 3;
  const GraspPlanResult metres = plan_grasp(small.vertices(), normals, Eigen::Vector3d::Zero(), o);
  ASSERT_EQ(metres.status, GraspStatus::kForceClosure) << metres.why;
  const CertificateCheck check = verify_certificate(metres.contacts, Eigen::Vector3d::Zero(), o.wrenches, metres.certificate);
  EXPECT_TRUE(check.valid) << check.reason;
  EXPECT_LT(check.hadamard_ratio, 1e-6);
  const GraspPlanResult millimetres = plan_grasp(1000.0 * small.vertices(), normals, Eigen::Vector3d::Zero(), o);
  ASSERT_EQ(millimetres.status, GraspStatus::kForceClosure) << millimetres.why;
  EXPECT_EQ(metres.candidate_indices, millimetres.candidate_indices);
}

// By default the first n-1 fingers are re-drawn when they are force closure on their own (the
// thesis' "not in force-closure"): no returned grasp has such first fingers, for either method.
TEST(GraspPlannerTest, FirstFingersAreNotForceClosureByDefault) {
  const Candidates c = sphere_candidates();
  WrenchOptions w;
  w.torque_length = c.length;
  const GraspCandidates candidates(c.positions, c.normals, c.com, w);
  std::int64_t redrawn = 0;
  for (const ForceClosureMethod method : {ForceClosureMethod::kNew, ForceClosureMethod::kClassic}) {
    for (const bool best_only : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 15; ++seed) {
        GraspPlannerOptions o;
        o.wrenches = w;
        o.method = method;
        o.new_test.best_basis_only = best_only;
        o.seed = seed;
        const GraspPlanResult r = plan_grasp(candidates, o);
        ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
        WrenchMatrix first(6, 9);
        for (int k = 0; k < 3; ++k) first.middleCols(3 * k, 3) = candidates.edge_wrenches().middleCols(3 * r.candidate_indices[static_cast<std::size_t>(k)], 3);
        EXPECT_FALSE(hull_force_closure(first).force_closure) << "seed " << seed;
        redrawn += r.rejected_closed;
      }
    }
  }
  EXPECT_GT(redrawn, 0);  // the sphere has closed first fingers: the option did something
}

TEST(GraspPlannerTest, FewerCandidatesThanFingersIsAStatus) {
  const Candidates c = sphere_candidates();
  const GraspPlanResult r =
      plan_grasp(c.positions.topRows(3), c.normals.topRows(3), c.com, GraspPlannerOptions{});
  EXPECT_EQ(r.status, GraspStatus::kNoGrasp);
  EXPECT_EQ(r.reason, NoGraspReason::kTooFewCandidates);
  EXPECT_FALSE(r.why.empty());
}

TEST(GraspPlannerTest, FlatHandleWithParallelNormalsIsAStatus) {
  Eigen::MatrixXd p(100, 3);
  Eigen::MatrixXd n(100, 3);
  for (int i = 0; i < 100; ++i) {
    p.row(i) << 0.01 * (i % 10), 0.01 * (i / 10), 0.0;
    n.row(i) << 0.0, 0.0, 1.0;
  }
  const GraspPlanResult r = plan_grasp(p, n, Eigen::Vector3d(0.05, 0.05, -0.01), GraspPlannerOptions{});
  EXPECT_EQ(r.status, GraspStatus::kNoGrasp);
  EXPECT_EQ(r.reason, NoGraspReason::kOneSidedCones);
}

TEST(GraspPlannerTest, AlignedCandidatesAreAStatus) {
  Eigen::MatrixXd p(20, 3);
  Eigen::MatrixXd n(20, 3);
  for (int i = 0; i < 20; ++i) {
    p.row(i) << 0.01 * i, 0.0, 0.0;
    n.row(i) << 0.0, std::cos(i), std::sin(i);
  }
  const GraspPlanResult r = plan_grasp(p, n, Eigen::Vector3d::Zero(), GraspPlannerOptions{});
  EXPECT_EQ(r.reason, NoGraspReason::kAlignedCandidates);
}

TEST(GraspPlannerTest, ExhaustedBudgetIsAStatus) {
  // Four candidates clustered on one cap of the sphere: never force closure.
  const Candidates c = sphere_candidates();
  Eigen::MatrixXd p = c.positions.topRows(45);  // north pole and the first ring
  Eigen::MatrixXd n = c.normals.topRows(45);
  GraspPlannerOptions o;
  o.max_nth_tests = 2000;
  const GraspPlanResult r = plan_grasp(p, n, c.com, o);
  EXPECT_EQ(r.status, GraspStatus::kNoGrasp);
  EXPECT_TRUE(r.reason == NoGraspReason::kBudgetExhausted || r.reason == NoGraspReason::kOneSidedCones)
      << to_string(r.reason);
}

// A search that ends empty-handed says where its draws went. A hand whose last finger only
// reaches points beside the others' (here: min_spacing wider than the last finger's patch)
// tests no nth finger at all, and the message says so.
TEST(GraspPlannerTest, ExhaustedBudgetSaysWhereTheDrawsWent) {
  const Candidates c = sphere_candidates();
  GraspPlannerOptions o;
  o.wrenches.torque_length = c.length;
  o.min_spacing = 0.02;
  o.max_first_draws = 5000;
  o.time_budget_ms = 0.0;
  o.finger_candidates.assign(4, {});
  for (int i = 0; i < static_cast<int>(c.positions.rows()); ++i) o.finger_candidates[0].push_back(i);
  o.finger_candidates[1] = o.finger_candidates[0];
  o.finger_candidates[2] = o.finger_candidates[0];
  // The last finger reaches two points by the north pole only, and the first finger always
  // touches a third point a few millimetres from both: no nth finger is ever 2 cm from it.
  o.finger_candidates[3] = {0, 1};
  o.finger_candidates[0] = {2};
  ASSERT_LT((c.positions.row(2) - c.positions.row(0)).norm(), 0.02);
  ASSERT_LT((c.positions.row(2) - c.positions.row(1)).norm(), 0.02);
  const GraspPlanResult r = plan_grasp(c.positions, c.normals, c.com, o);
  ASSERT_EQ(r.reason, NoGraspReason::kBudgetExhausted) << r.why;
  EXPECT_EQ(r.nth_tests, 0);
  EXPECT_GT(r.rejected_nth_spacing, 0);
  EXPECT_NE(r.why.find("5000 draws of 3 fingers:"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("nth fingers too close to the others"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("below the quality threshold"), std::string::npos) << r.why;
}

TEST(GraspPlannerTest, InvalidInputThrowsNamingTheValue) {
  const Candidates c = sphere_candidates();
  GraspPlannerOptions o;
  o.fingers = 3;
  EXPECT_THROW(plan_grasp(c.positions, c.normals, c.com, o), std::invalid_argument);
  o = GraspPlannerOptions{};
  o.alpha = 1.5;
  try {
    plan_grasp(c.positions, c.normals, c.com, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos);
  }
  Eigen::MatrixXd bad = c.normals;
  bad.row(3).setZero();
  EXPECT_THROW(plan_grasp(c.positions, bad, c.com, GraspPlannerOptions{}), std::invalid_argument);
  EXPECT_THROW(plan_grasp(c.positions, c.normals.leftCols(2), c.com, GraspPlannerOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gbc
