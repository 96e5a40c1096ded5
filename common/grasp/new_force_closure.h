#pragma once

#include <Eigen/Core>
#include <vector>

#include "grasp/contact_wrenches.h"
#include "grasp/wrench_basis.h"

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
  bool best_basis_only = false;      ///< true: only the eq. 4.29 best basis (5.2.2 rapidity test, one 6x6 product per gamma); false: every basis (5.2.1)
  double tolerance = 1e-6;           ///< accept when min_i(-beta_i) > tolerance * (1 + sum_i |beta_i|): every coefficient of the normalised zero combination (1, -beta) / (1 + sum |beta|) of the 7 wrenches exceeds it (strict, with a margin above the LP reference's 1e-7)
  WrenchBasisOptions basis;          ///< rank threshold of the bases and the quality measure that orders them
};

/// Outcome of one candidate.
struct NewForceClosureOutcome {
  bool accepted = false;   ///< true: the n fingers are force closure (prop. 21, sufficient)
  int basis = -1;          ///< index into bases() of the basis that proved it
  int gamma = -1;          ///< column of the candidate matrix that proved it
  Wrench coefficients = Wrench::Zero();  ///< beta = B^-1 gamma, all strictly negative when accepted
  int products = 0;        ///< 6x6 matrix-vector products spent (cost diagnostic)
};

/// The prop. 21 test for a fixed set of n-1 fingers: built once (bases enumerated and factorised),
/// then each candidate nth finger costs one 6x6 product per (basis, gamma) pair tried, stopping at
/// the first success.
///
/// Soundness: gamma = B beta with beta < 0 means {gamma, b_1..b_6} positively span R^6 (prop. 15),
/// so the n fingers' primitive wrenches do (the normal wrench is a positive combination of its own
/// cone's edges). The test never accepts a non-force-closure grasp; it may reject force-closure
/// grasps (it is not complete: table 5.4).
class NewForceClosureTest {
 public:
  /// @param first_wrenches 6 x k primitive wrenches of the first n-1 fingers (k = (n-1) m).
  /// @param options        which bases, tolerance.
  /// @throws std::invalid_argument if the tolerance is negative or not finite.
  explicit NewForceClosureTest(const Eigen::Ref<const WrenchMatrix>& first_wrenches,
                               const NewForceClosureOptions& options = {});

  /// The rank-6 bases, best quality first (options.basis.measure); empty if the fingers are (nearly) aligned.
  const std::vector<WrenchBasis>& bases() const { return bases_; }
  /// quality(L) (4.5.2): the best basis' quality (options.basis.measure); 0 without bases.
  double quality() const { return basis_set_quality(bases_); }
  const NewForceClosureOptions& options() const { return options_; }

  /// Tests a candidate nth finger.
  /// @param gammas 6 x q candidate wrenches of the nth finger, tried in column order (build them
  ///        with nth_finger_wrenches).
  NewForceClosureOutcome test(const Eigen::Ref<const WrenchMatrix>& gammas) const;

 private:
  NewForceClosureOptions options_;
  std::vector<WrenchBasis> bases_;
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
