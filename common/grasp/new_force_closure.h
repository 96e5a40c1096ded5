#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "grasp/contact_wrenches.h"
#include "grasp/wrench_basis.h"
#include "grasp/wrench_determinants.h"

namespace gbc {

/// Which wrenches of the nth finger's cone are offered to the test.
enum class NthFingerWrenches {
  kNormal,          ///< the normal-force wrench only (thesis 5.2: "we choose the wrench associated to the normal force")
  kEdges,           ///< every primitive (edge) wrench of its linearised cone
  kNormalAndEdges,  ///< the normal wrench first, then every edge wrench
};

/// Options of the new sufficient test (prop. 21).
struct NewForceClosureOptions {
  NthFingerWrenches nth_wrenches = NthFingerWrenches::kNormal;  ///< wrenches of the nth finger tried as gamma
  bool best_basis_only = false;      ///< true: only the best basis by basis.measure, Best_Basis (5.2.2 rapidity test, one 6x6 product per gamma); false: every basis (5.2.1)
  double tolerance = 1e-6;           ///< accept when min_i(-beta_i) > tolerance * (1 + sum_i |beta_i|): every coefficient of the normalised zero combination (1, -beta) / (1 + sum |beta|) of the 7 wrenches exceeds it (strict, with a margin above the LP reference's 1e-7). Relative by construction: beta = B^-1 gamma does not change when the force or torque unit (or torque_length) does
  WrenchBasisOptions basis;          ///< rank threshold of the bases and the quality measure that orders them
};

/// Outcome of one candidate.
struct NewForceClosureOutcome {
  bool accepted = false;   ///< true: the n fingers are force closure (prop. 21, sufficient)
  int basis = -1;          ///< index into bases() of the basis that proved it
  std::array<int, 6> columns{};  ///< that basis' columns in the n-1 fingers' wrench matrix (increasing)
  int gamma = -1;          ///< column of the candidate matrix that proved it
  Wrench coefficients = Wrench::Zero();  ///< beta = B^-1 gamma, all strictly negative when accepted
  int facet_rejections = 0;  ///< candidate wrenches rejected by a facet of the n-1 fingers' wrench cone (cost diagnostic)
  int bases_checked = 0;     ///< (basis, gamma) pairs whose signs were checked (cost diagnostic)
  int products = 0;          ///< B^-1 gamma computed (a solve or a product with a kept inverse; cost diagnostic)
};

/// The prop. 21 test for a fixed set of n-1 fingers: their bases are found once (reset), then
/// each candidate nth finger is tested, stopping at the first basis that proves it, tried in
/// order of decreasing quality.
///
/// Cost (k = 9, the thesis' n = 4, m = 3). reset eliminates the n-1 fingers' unit wrenches once in
/// pivot coordinates (WrenchDeterminants: ~600 flops); Best_Basis is the largest of the 84
/// normalised volumes, read off the minors of M, and a quality threshold is often decided by
/// the elimination's bound alone. No basis is factorised until it is tried: the first time by a
/// direct solve, from the second use on by an inverse kept for the draw (alpha < 1 tries many
/// nth fingers with the same bases). With more than one basis, a candidate wrench gamma is
/// checked (from the second candidate since reset on) against the facets of the cone spanned by
/// the n-1 fingers' wrenches: if B beta = gamma with beta < 0 then -gamma is inside that cone, so
/// a facet with -gamma on its far side rejects gamma for every basis at once (at most k - 5
/// flops per facet once y = A^-1 gamma is known). The facets are the 5-subsets T whose hyperplane
/// has every other wrench on one side, read off the signs of the determinants. A gamma no facet
/// rejects gets the Cramer numerators det[T, gamma] of all 5-subsets (~300 flops), which give the
/// signs of beta = B^-1 gamma for every basis (beta_i = (-1)^(5-i) det[B without b_i, gamma] /
/// det B); only the bases whose signs are all negative are checked for rank, then tried in
/// best-first order with the tolerance. The facet and sign screens only decide which bases are
/// worth trying, so the outcome is the one of trying every basis in order, as in 5.2.1.
///
/// Soundness: gamma = B beta with beta < 0 means {gamma, b_1..b_6} positively span R^6 (prop. 15),
/// so the n fingers' primitive wrenches do (the normal wrench is a positive combination of its own
/// cone's edges). The test never accepts a non-force-closure grasp; it may reject force-closure
/// grasps (it is not complete: table 5.4).
///
/// Not thread-safe: test() fills caches (facets, inverses); use one object per thread.
class NewForceClosureTest {
 public:
  /// A test with no fingers yet (reset gives them); every candidate is rejected until then.
  /// @throws std::invalid_argument if the tolerance or the basis options are invalid.
  explicit NewForceClosureTest(const NewForceClosureOptions& options = {});

  /// @param first_wrenches 6 x k primitive wrenches of the first n-1 fingers (k = (n-1) m, at most 24).
  /// @param options        which bases, tolerance.
  /// @throws std::invalid_argument if the tolerance is negative or not finite, or k > 24.
  explicit NewForceClosureTest(const Eigen::Ref<const WrenchMatrix>& first_wrenches,
                               const NewForceClosureOptions& options = {});

  /// Re-targets the test to other n-1 fingers, reusing every buffer (no allocation once sized).
  /// @param first_wrenches as in the constructor (k < 6: no bases).
  /// @param min_quality    a quality threshold (4.5.2) the caller will apply: when quality(L) is
  ///        certainly below it the work stops early (below_min_quality(); with the default
  ///        measure most such draws are decided by WrenchDeterminants::volume_bound, the rest
  ///        from the minors alone). 0: no early stop. Ignored for kSimplexVolume.
  void reset(const Eigen::Ref<const WrenchMatrix>& first_wrenches, double min_quality = 0.0);

  /// True when reset stopped because quality(L) < min_quality: quality() is then a value below
  /// min_quality (an upper bound of quality(L), or quality(L) itself), and the test has no bases.
  bool below_min_quality() const { return below_min_quality_; }

  /// True when the fingers have a rank-6 basis (quality() > 0); cheap right after reset.
  bool has_bases() const { return best_ >= 0; }
  /// Rank-6 bases the test uses (at most max_bases, 1 with best_basis_only); 0 if the fingers are (nearly) aligned.
  int basis_count() const;
  /// quality(L) (4.5.2): the best basis' quality (options.basis.measure); 0 without bases.
  /// Right after reset for the default measure: the largest normalised volume is read off the
  /// determinants, and only that basis' rank is checked.
  double quality() const { return quality_; }
  /// The bases, best quality first (options.basis.measure), each factorised; built on first call.
  const std::vector<WrenchBasis>& bases() const;
  const NewForceClosureOptions& options() const { return options_; }

  /// True when the n-1 fingers' own wrenches are already force closure (they positively span
  /// R^6: rank 6 and no facet, i.e. no 5 of them span a hyperplane with all the others on one
  /// side). Then any nth finger completes the grasp; the thesis' syntheses (5.2.1, 5.2.2) draw
  /// first fingers "not in force-closure". For 9 wrenches (three fingers, m = 3) a strictly
  /// positive dependency in pivot coordinates decides it (has_strictly_positive_dependency, margin
  /// 1e-12); otherwise the facet search, exact up to the sign of numerically zero determinants
  /// (rank ratio below 1e-12 counts as on the hyperplane), which usually stops at the first facet.
  bool first_fingers_closure() const;

  /// Tests a candidate nth finger.
  /// @param gammas 6 x q candidate wrenches of the nth finger, tried in column order (build them
  ///        with nth_finger_wrenches).
  NewForceClosureOutcome test(const Eigen::Ref<const WrenchMatrix>& gammas) const;

 private:
  struct Facet {
    int five = 0;                        // 5-subset (positions) spanning the facet hyperplane
    double side = 0.0;                   // +1 / -1: the sign of det[T, w] for the cone's wrenches w
    int terms = -1;                      // coefficients in pivot coordinates (-1: not computed yet)
    std::array<int, 6> rows;             // side * det[T, x] = sum_i coefficients_i * y(rows_i), y = A^-1 x
    std::array<double, 6> coefficients;
    double scale = 0.0;                  // sum_i |coefficients_i|: rejections need a value above 1e-9 scale max|y|
  };
  // Best-first order of sixes: decreasing quality, ties in lexicographic column order.
  double quality_of(int six) const {
    return scores_current_ ? scores_.quality[static_cast<std::size_t>(six)] : std::abs(determinants_.determinant(six));
  }
  bool before(int a, int b) const {
    const double qa = quality_of(a), qb = quality_of(b);
    return qa != qb ? qa > qb : determinants_.six_columns(a) < determinants_.six_columns(b);
  }
  // Every basis, default measure: validity (the rank test) is checked only for the bases whose
  // Cramer signs pass, so the C(k, 6) rank ratios are not needed per draw.
  bool lazy_validity() const {
    return !options_.best_basis_only && options_.basis.max_bases == 0 &&
           options_.basis.measure == BasisQuality::kNormalisedVolume;
  }
  void score_all() const;                 // scores_ for every six, and valid_
  bool scan_facets(bool stop_at_first) const;  // continues the facet search; true when one was found
  bool facet_rejects(const Wrench& y, NewForceClosureOutcome& out) const;  // y = A^-1 gamma
  bool try_basis(int six, const Wrench& gamma, int g, NewForceClosureOutcome& out) const;
  const Eigen::Matrix<double, 6, 6>& inverse_of(int six) const;

  NewForceClosureOptions options_;
  WrenchDeterminants determinants_;
  mutable int best_ = -1;        // Best_Basis (a six), -1 without bases (set by reset, or by its deferred scoring)
  bool below_min_quality_ = false;
  mutable double quality_ = 0.0;
  mutable bool scored_ = false;          // valid_ is final for this draw
  mutable bool scores_current_ = false;  // scores_ was computed for this draw
  mutable SixSubsetScores scores_;  // every six, once scored_ (only the best one's quality before)
  mutable std::vector<int> valid_;  // sixes the test uses (rank 6; the max_bases best; or Best_Basis), in no order
  mutable std::size_t facet_scan_ = 0;      // fives examined so far by the facet search
  mutable std::vector<Facet> facets_;       // facets found so far (all of them once facet_scan_ is C(k, 5))
  mutable std::vector<int> six_sign_;       // per six: sign of its determinant, 0 when numerically singular
  mutable std::size_t last_facet_ = 0;      // the facet that rejected last is tried first
  mutable int tested_ = 0;                  // candidate wrenches tested since reset
  mutable std::vector<double> numerators_;  // det[T, gamma] per five
  mutable std::vector<int> passed_;         // sixes whose signs passed the Cramer screen, for one gamma
  mutable std::vector<int> inverted_;       // sixes whose inverse is in inverses_ (same order)
  mutable int solved_ = -1;                 // six solved once without an inverse (the second use inverts it)
  mutable std::vector<Eigen::Matrix<double, 6, 6>> inverses_;
  mutable bool bases_ready_ = false;
  mutable std::vector<WrenchBasis> bases_;
};

/// The columns the test tries for one nth finger, as selected by `which`.
/// @param edge_wrenches 6 x m primitive wrenches of the finger; @param normal_wrench its normal wrench.
/// @return 6 x 1 (kNormal), 6 x m (kEdges) or 6 x (m + 1) (kNormalAndEdges, normal first).
WrenchMatrix nth_finger_wrenches(const Eigen::Ref<const WrenchMatrix>& edge_wrenches,
                                 const Wrench& normal_wrench, NthFingerWrenches which);

/// True when beta is strictly negative with the margin of NewForceClosureOptions::tolerance:
/// min_i(-beta_i) > tolerance * (1 + sum_i |beta_i|).
bool strictly_negative(const Wrench& beta, double tolerance);

}  // namespace gbc
