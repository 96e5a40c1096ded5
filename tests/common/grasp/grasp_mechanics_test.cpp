#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "grasp/contact.h"
#include "grasp/contact_wrenches.h"
#include "grasp/new_force_closure.h"
#include "grasp/wrench_basis.h"

namespace gbc {
namespace {

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

TEST(ContactTest, NormalisesAndRejectsBadData) {
  const Contact c(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0, 0, 2), 4);
  EXPECT_NEAR((c.normal() - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_EQ(c.part(), 4);
  EXPECT_THROW(Contact(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(Contact(Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d(0, 0, 1)), std::invalid_argument);
}

TEST(FrictionConeTest, EdgesAreUnitInwardAtTheConeHalfAngle) {
  std::mt19937_64 rng(3);
  for (int m : {3, 4, 7}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d n = random_unit(rng);
      WrenchOptions o;
      o.mu = 0.3 + 0.1 * trial / 20.0;
      o.edges = m;
      const Eigen::Matrix3Xd l = friction_cone_edges(n, o);
      ASSERT_EQ(l.cols(), m);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int j = 0; j < m; ++j) {
        EXPECT_NEAR(l.col(j).norm(), 1.0, 1e-12);
        EXPECT_NEAR(std::acos(-l.col(j).dot(n)), std::atan(o.mu), 1e-12);  // into the object
        sum += l.col(j);
      }
      // Evenly spread around -n: their sum points along -n.
      EXPECT_NEAR(sum.normalized().dot(-n), 1.0, 1e-12);
    }
  }
}

TEST(FrictionConeTest, InvalidOptionsThrow) {
  WrenchOptions o;
  o.edges = 2;
  EXPECT_THROW(friction_cone_edges(Eigen::Vector3d::UnitZ(), o), std::invalid_argument);
  o.edges = 3;
  o.mu = 0.0;
  EXPECT_THROW(friction_cone_edges(Eigen::Vector3d::UnitZ(), o), std::invalid_argument);
  o.mu = 0.5;
  o.torque_length = -1.0;
  EXPECT_THROW(check_wrench_options(o), std::invalid_argument);
}

TEST(PrimitiveWrenchTest, TorqueAboutTheCentreOfMassWithOptionalScale) {
  const Contact c(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(0.2, 0.3, 1.0));
  const Eigen::Vector3d com(0.1, -0.2, 0.3);
  WrenchOptions o;
  const WrenchMatrix w = contact_wrenches(c, com, o);
  const Eigen::Matrix3Xd l = friction_cone_edges(c.normal(), o);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR((w.col(j).head<3>() - l.col(j)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((w.col(j).tail<3>() - (c.position() - com).cross(l.col(j))).norm(), 0.0, 1e-14);
  }
  o.torque_length = 2.0;
  const WrenchMatrix ws = contact_wrenches(c, com, o);
  EXPECT_NEAR((ws.bottomRows<3>() * 2.0 - w.bottomRows<3>()).norm(), 0.0, 1e-14);
  EXPECT_NEAR((ws.topRows<3>() - w.topRows<3>()).norm(), 0.0, 1e-14);
}

TEST(PrimitiveWrenchTest, NormalWrenchIsAStrictlyPositiveCombinationOfTheEdges) {
  const Contact c(Eigen::Vector3d(0.3, -0.1, 0.2), Eigen::Vector3d(-0.4, 0.8, 0.1));
  const WrenchOptions o;
  const WrenchMatrix w = contact_wrenches(c, Eigen::Vector3d::Zero(), o);
  const Wrench g = normal_wrench(c, Eigen::Vector3d::Zero(), o);
  const Eigen::Vector3d lambda = w.colPivHouseholderQr().solve(g);
  EXPECT_NEAR((w * lambda - g).norm(), 0.0, 1e-12);
  EXPECT_GT(lambda.minCoeff(), 0.0);
}

TEST(WrenchBasisTest, RegularSimplexScoresOne) {
  // Vertices e_i - e_7 of the standard simplex in R^7 have Gram matrix I + J (edges sqrt 2);
  // its Cholesky factor gives six 6-D vectors forming, with the origin, a regular 6-simplex.
  const Eigen::Matrix<double, 6, 6> gram =
      Eigen::Matrix<double, 6, 6>::Identity() + Eigen::Matrix<double, 6, 6>::Ones();
  const Eigen::Matrix<double, 6, 6> l = gram.llt().matrixL();
  const Eigen::Matrix<double, 6, 6> b = l.transpose();  // columns with Gram b^T b = gram
  EXPECT_NEAR(simplex_quality(b), 1.0, 1e-12);
  EXPECT_NEAR(simplex_quality(3.7 * b), 1.0, 1e-12);  // scale invariant
  // A flattened simplex scores less.
  Eigen::Matrix<double, 6, 6> flat = b;
  flat.row(5) *= 0.1;
  EXPECT_LT(simplex_quality(flat), 0.2);
  EXPECT_GT(simplex_quality(flat), 0.0);
}

TEST(WrenchBasisTest, AtMostEightyFourBasesForThreeFingersBestFirst) {
  const WrenchOptions o;
  const std::vector<Contact> fingers{Contact({1, 0, 0}, {1, 0, 0}), Contact({0, 1, 0}, {0, 1, 0}),
                                     Contact({0, 0, 1}, {0, 0, 1})};
  const WrenchMatrix w = grasp_wrench_matrix(fingers, Eigen::Vector3d::Zero(), o);
  ASSERT_EQ(w.cols(), 9);
  const std::vector<WrenchBasis> bases = enumerate_wrench_bases(w);
  EXPECT_GT(bases.size(), 0u);
  EXPECT_LE(bases.size(), 84u);
  for (std::size_t i = 1; i < bases.size(); ++i) EXPECT_GE(bases[i - 1].quality, bases[i].quality);
  for (const WrenchBasis& b : bases) {
    EXPECT_NEAR((b.inverse * b.matrix - Eigen::Matrix<double, 6, 6>::Identity()).norm(), 0.0, 1e-8);
    EXPECT_GT(b.quality, 0.0);
    EXPECT_LE(b.quality, 1.0 + 1e-12);
    // The Laplace-expansion determinant and quality match the direct ones.
    EXPECT_NEAR(b.determinant, b.matrix.determinant(), 1e-12 * std::abs(b.matrix.determinant()) + 1e-15);
    EXPECT_NEAR(b.simplex_volume, simplex_quality(b.matrix), 1e-12);
    EXPECT_LE(b.simplex_volume, 1.0 + 1e-12);
    // Default measure: the volume of the unit-normalised wrenches, |det| / prod |b_i|.
    double norms = 1.0;
    for (int i = 0; i < 6; ++i) norms *= b.matrix.col(i).norm();
    EXPECT_NEAR(b.quality, std::abs(b.matrix.determinant()) / norms, 1e-12);
    EXPECT_DOUBLE_EQ(b.quality, b.hadamard_ratio);
  }
  EXPECT_DOUBLE_EQ(basis_set_quality(bases), bases.front().quality);
  // The eq. 4.29 measure orders by simplex volume instead; same bases.
  WrenchBasisOptions printed;
  printed.measure = BasisQuality::kSimplexVolume;
  const std::vector<WrenchBasis> by_simplex = enumerate_wrench_bases(w, printed);
  ASSERT_EQ(by_simplex.size(), bases.size());
  for (std::size_t i = 1; i < by_simplex.size(); ++i) EXPECT_GE(by_simplex[i - 1].quality, by_simplex[i].quality);
  for (const WrenchBasis& b : by_simplex) EXPECT_DOUBLE_EQ(b.quality, b.simplex_volume);
  // Best_Basis alone (max_bases = 1) is the front of the full list, for either measure.
  printed.max_bases = 1;
  const std::vector<WrenchBasis> best = enumerate_wrench_bases(w, printed);
  ASSERT_EQ(best.size(), 1u);
  EXPECT_EQ(best.front().columns, by_simplex.front().columns);
}

// Prop. 18: wrenches of three aligned contacts are at most of rank 5, whatever the normals.
TEST(WrenchBasisTest, ThreeAlignedContactsNeverGiveRankSix) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    const Eigen::Vector3d d = random_unit(rng);
    std::vector<Contact> fingers;
    for (int k = 0; k < 3; ++k) fingers.emplace_back(a + u(rng) * d, random_unit(rng));
    WrenchOptions o;
    o.edges = 3 + trial % 4;
    const WrenchMatrix w = grasp_wrench_matrix(fingers, Eigen::Vector3d(u(rng), u(rng), u(rng)), o);
    EXPECT_LE(wrench_rank(w, 1e-9), 5) << "trial " << trial;
    if (o.edges == 3) {
      EXPECT_TRUE(enumerate_wrench_bases(w).empty()) << "trial " << trial;
    }
  }
}

// Prop. 20: wrenches of three non-aligned contacts are of rank 6, whatever the normals.
TEST(WrenchBasisTest, ThreeNonAlignedContactsAlwaysGiveRankSix) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Contact> fingers;
    for (int k = 0; k < 3; ++k) fingers.emplace_back(Eigen::Vector3d(u(rng), u(rng), u(rng)), random_unit(rng));
    const Eigen::Vector3d e1 = fingers[1].position() - fingers[0].position();
    const Eigen::Vector3d e2 = fingers[2].position() - fingers[0].position();
    if (e1.cross(e2).norm() < 0.05 * e1.norm() * e2.norm()) continue;  // too close to aligned
    const WrenchOptions o;
    const WrenchMatrix w = grasp_wrench_matrix(fingers, Eigen::Vector3d::Zero(), o);
    EXPECT_EQ(wrench_rank(w, 1e-9), 6) << "trial " << trial;
    EXPECT_FALSE(enumerate_wrench_bases(w).empty()) << "trial " << trial;
  }
}

Contact on_unit_sphere(const Eigen::Vector3d& direction) {
  return Contact(direction.normalized(), direction);
}

TEST(NewForceClosureTest, AcceptsAStrictlyNegativeCombinationOnly) {
  // Three fingers at vertices of a regular tetrahedron inscribed in the unit sphere; the fourth
  // at its last vertex completes a force-closure grasp.
  const WrenchOptions o;
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  const std::vector<Contact> first{on_unit_sphere({1, 1, 1}), on_unit_sphere({1, -1, -1}),
                                   on_unit_sphere({-1, 1, -1})};
  const NewForceClosureTest test(grasp_wrench_matrix(first, c, o));
  ASSERT_FALSE(test.bases().empty());
  const Contact opposite = on_unit_sphere({-1, -1, 1});
  const NewForceClosureOutcome yes = test.test(nth_finger_wrenches(
      contact_wrenches(opposite, c, o), normal_wrench(opposite, c, o), NthFingerWrenches::kNormalAndEdges));
  EXPECT_TRUE(yes.accepted);
  EXPECT_LT(yes.coefficients.maxCoeff(), 0.0);
  ASSERT_GE(yes.basis, 0);
  EXPECT_EQ(yes.columns, test.bases()[static_cast<std::size_t>(yes.basis)].columns);

  // Four fingers within 20 degrees of the north pole: every cone edge pushes down (mu = 0.5 is
  // 26.6 degrees < 70), so nothing resists an upward pull: never force closure.
  const std::vector<Contact> cap{on_unit_sphere({0.3, 0, 1}), on_unit_sphere({-0.15, 0.26, 1}),
                                 on_unit_sphere({-0.15, -0.26, 1})};
  const NewForceClosureTest cap_test(grasp_wrench_matrix(cap, c, o));
  ASSERT_FALSE(cap_test.bases().empty());
  const Contact pole = on_unit_sphere({0.05, 0.05, 1});
  const NewForceClosureOutcome no = cap_test.test(nth_finger_wrenches(
      contact_wrenches(pole, c, o), normal_wrench(pole, c, o), NthFingerWrenches::kNormalAndEdges));
  EXPECT_FALSE(no.accepted);
  // Every cap wrench pushes down and -gamma pulls up: a facet of the three fingers' wrench cone
  // rejects each of the 4 candidate wrenches before any basis is looked at.
  EXPECT_EQ(no.facet_rejections, 4);
  EXPECT_EQ(no.bases_checked, 0);
  EXPECT_EQ(no.products, 0);
  EXPECT_TRUE(strictly_negative(-Wrench::Ones(), 1e-6));
  Wrench almost = -Wrench::Ones();
  almost(2) = -1e-9;
  EXPECT_FALSE(strictly_negative(almost, 1e-6));
}

// Three contacts on a 5 mm sphere about the origin, fourth opposite: in metres without a torque
// length the torques are ~2e-3 and the plain Hadamard ratio of every basis is below the 1e-6
// threshold (an absolute test finds no basis); the relative rank ratio is unit-free.
TEST(WrenchBasisTest, RankToleranceIsRelativeToTheWrenchesOwnScale) {
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  const std::vector<Eigen::Vector3d> dirs{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  auto grasp = [&](double radius) {
    std::vector<Contact> contacts;
    for (const Eigen::Vector3d& d : dirs) contacts.emplace_back(radius * d.normalized(), d);
    return contacts;
  };
  const WrenchOptions o;  // torque_length 0: torques in the positions' unit
  const std::vector<Contact> metres = grasp(0.005), millimetres = grasp(5.0);
  const std::vector<Contact> first_m(metres.begin(), metres.begin() + 3), first_mm(millimetres.begin(), millimetres.begin() + 3);
  const WrenchMatrix w_m = grasp_wrench_matrix(first_m, c, o), w_mm = grasp_wrench_matrix(first_mm, c, o);
  const std::vector<WrenchBasis> b_m = enumerate_wrench_bases(w_m), b_mm = enumerate_wrench_bases(w_mm);
  ASSERT_FALSE(b_m.empty());
  ASSERT_EQ(b_m.size(), b_mm.size());
  // The same bases (quality orders them differently: it is in the wrenches' own units).
  auto same_columns = [&](const std::array<int, 6>& columns) {
    for (const WrenchBasis& other : b_mm)
      if (other.columns == columns) return &other;
    return static_cast<const WrenchBasis*>(nullptr);
  };
  for (const WrenchBasis& b : b_m) {
    EXPECT_LT(b.hadamard_ratio, 1e-6);  // what the absolute threshold compared
    const WrenchBasis* mm = same_columns(b.columns);
    ASSERT_NE(mm, nullptr);
    EXPECT_NEAR(b.rank_ratio, mm->rank_ratio, 1e-9 * mm->rank_ratio);
    EXPECT_NEAR(b.rank_ratio, relative_hadamard_ratio(b.matrix, wrench_row_scales(w_m)), 1e-12);
  }
  // Both unit choices accept the fourth finger; a basis' coefficients do not depend on the unit.
  const NewForceClosureTest t_m(w_m), t_mm(w_mm);
  const Wrench gamma_m = normal_wrench(metres[3], c, o), gamma_mm = normal_wrench(millimetres[3], c, o);
  const NewForceClosureOutcome a_m = t_m.test(gamma_m);
  ASSERT_TRUE(a_m.accepted);
  ASSERT_TRUE(t_mm.test(gamma_mm).accepted);
  const WrenchBasis* mm = same_columns(a_m.columns);
  ASSERT_NE(mm, nullptr);
  const Wrench beta_mm = mm->inverse * gamma_mm;
  EXPECT_LT((a_m.coefficients - beta_mm).norm(), 1e-9 * beta_mm.norm());
  // The threshold itself still separates: rank-5 wrenches (three aligned contacts) score ~0.
  std::vector<Contact> aligned{Contact({0, 0, 0.001}, {1, 0, 0}), Contact({0, 0, 0.002}, {0, 1, 0}),
                               Contact({0, 0, 0.004}, {1, 1, 1})};
  EXPECT_TRUE(enumerate_wrench_bases(grasp_wrench_matrix(aligned, c, o)).empty());
}

TEST(WrenchBasisTest, RelativeHadamardRatioIgnoresRowUnits) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Matrix<double, 6, 6> b;
  for (int r = 0; r < 6; ++r)
    for (int col = 0; col < 6; ++col) b(r, col) = g(rng);
  const WrenchRowScales s{2.0, 3.0};
  Eigen::Matrix<double, 6, 6> scaled = b;
  scaled.topRows<3>() *= 7.0;
  scaled.bottomRows<3>() *= 1e-3;
  const double ratio = relative_hadamard_ratio(b, s);
  EXPECT_GT(ratio, 0.0);
  EXPECT_LE(ratio, 1.0);
  EXPECT_NEAR(relative_hadamard_ratio(scaled, WrenchRowScales{7.0 * s.force, 1e-3 * s.torque}), ratio, 1e-12);
  EXPECT_EQ(relative_hadamard_ratio(b, WrenchRowScales{1.0, 0.0}), 0.0);
}

// Wrenches of three random contacts on the unit sphere about its centre.
WrenchMatrix random_first_fingers(std::mt19937_64& rng, const WrenchOptions& o) {
  std::vector<Contact> fingers;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = random_unit(rng);
    fingers.emplace_back(d, d);
  }
  return grasp_wrench_matrix(fingers, Eigen::Vector3d::Zero(), o);
}

// reset(first, min_quality) stops early exactly when quality(L) is below min_quality: a draw at
// or above it is never given up, and the quality of one below it is reported below it.
TEST(NewForceClosureTest, MinQualityStopsOnlyBelowTheThreshold) {
  std::mt19937_64 rng(29);
  const WrenchOptions o;
  NewForceClosureTest full, early;
  int stopped = 0, bound_only = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const WrenchMatrix w = random_first_fingers(rng, o);
    full.reset(w);
    const double q = full.quality();
    for (const double th : {0.05, 0.15, 0.25, 0.35}) {
      early.reset(w, th);
      EXPECT_EQ(early.below_min_quality(), q < th) << "trial " << trial << " threshold " << th;
      if (early.below_min_quality()) {
        ++stopped;
        EXPECT_LT(early.quality(), th);
        EXPECT_GE(early.quality(), q);  // an upper bound of quality(L), or quality(L)
        EXPECT_FALSE(early.has_bases());
        bound_only += early.quality() > q;
      } else {
        EXPECT_EQ(early.quality(), q);
        EXPECT_EQ(early.has_bases(), full.has_bases());
      }
    }
  }
  EXPECT_GT(stopped, 200);     // not vacuous
  EXPECT_GT(bound_only, 50);   // the elimination's bound decides a good part alone
}

// The facet and sign screens only decide which bases are checked: the outcome equals trying
// every basis in quality order with B^-1 gamma, as enumerate_wrench_bases lists them.
TEST(NewForceClosureTest, ScreensGiveTheOutcomeOfTryingEveryBasisInOrder) {
  std::mt19937_64 rng(31);
  const WrenchOptions o;
  NewForceClosureOptions options;
  options.nth_wrenches = NthFingerWrenches::kNormalAndEdges;
  NewForceClosureTest reused(options);
  int accepted = 0, rejected_by_facets = 0, total = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const WrenchMatrix w = random_first_fingers(rng, o);
    reused.reset(w);
    const NewForceClosureTest fresh(w, options);
    const std::vector<WrenchBasis> listed = enumerate_wrench_bases(w, options.basis);
    ASSERT_EQ(fresh.basis_count(), static_cast<int>(listed.size()));
    ASSERT_EQ(reused.basis_count(), fresh.basis_count());
    EXPECT_DOUBLE_EQ(fresh.quality(), basis_set_quality(listed));
    for (std::size_t b = 0; b < listed.size(); ++b) EXPECT_EQ(fresh.bases()[b].columns, listed[b].columns);
    for (int t = 0; t < 20; ++t) {
      const Eigen::Vector3d d = random_unit(rng);
      const Contact nth(d, d);
      const WrenchMatrix gammas = nth_finger_wrenches(contact_wrenches(nth, Eigen::Vector3d::Zero(), o),
                                                      normal_wrench(nth, Eigen::Vector3d::Zero(), o), options.nth_wrenches);
      int want_basis = -1, want_gamma = -1;
      for (Eigen::Index g = 0; g < gammas.cols() && want_basis < 0; ++g) {
        for (std::size_t b = 0; b < listed.size(); ++b) {
          if (strictly_negative(listed[b].inverse * gammas.col(g), options.tolerance)) {
            want_basis = static_cast<int>(b);
            want_gamma = static_cast<int>(g);
            break;
          }
        }
      }
      const NewForceClosureOutcome got = fresh.test(gammas);
      const NewForceClosureOutcome again = reused.test(gammas);
      ++total;
      EXPECT_EQ(got.accepted, want_basis >= 0) << "trial " << trial << " nth " << t;
      EXPECT_EQ(got.basis, want_basis);
      EXPECT_EQ(got.gamma, want_gamma);
      EXPECT_EQ(again.accepted, got.accepted);
      EXPECT_EQ(again.basis, got.basis);
      if (got.accepted) {
        ++accepted;
        EXPECT_EQ(got.columns, listed[static_cast<std::size_t>(got.basis)].columns);
        EXPECT_EQ(got.coefficients, again.coefficients);
      }
      rejected_by_facets += got.facet_rejections;
    }
  }
  EXPECT_GT(accepted, total / 20);            // not vacuous
  EXPECT_GT(rejected_by_facets, total / 4);   // the facet screen does reject
}

}  // namespace
}  // namespace gbc
