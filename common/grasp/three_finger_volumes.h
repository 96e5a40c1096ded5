#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "grasp/contact_wrenches.h"

namespace gbc {

/// quality(L) of three fingers with three cone edges each (the thesis' n = 4, m = 3) in closed
/// form: the largest normalised volume |det U_S| over the 84 six-subsets S of their 9 unit
/// primitive wrenches U (what WrenchDeterminants::max_volume gives), in ~250 flops from
/// per-candidate factors, without eliminating the 6 x 9 matrix (~1,500 flops with the minors).
/// A planner drawing first fingers below a quality threshold (4.5.2) rejects most draws with it,
/// and the same null space says whether the three are force closure on their own
/// (force_closure), which the planner re-draws.
///
/// Why it holds. Finger i's wrenches are W_i = G_i E_i with E_i the 3 x 3 unit edge forces and
/// G_i = [I; [p_i - c]x / L], so W = [G_a G_b G_c] diag(E_a, E_b, E_c). The forces of three
/// contacts with zero net wrench are the pairwise squeezes (f_p, f_q) = (p_q - p_p, p_p - p_q),
/// three of them, which span the 3-D null space of G when the points are not aligned (prop. 20).
/// In wrench coefficients of U = W N^-1 (N the wrench norms) the null space is the 3 x 9 matrix K
/// whose block i is N_i E_i^-1 times the squeeze force on finger i, and by Jacobi's complementary
/// minors every 6 x 6 minor of U is a common factor times the 3 x 3 minor of K on the other three
/// columns: |det U_S| = s_a s_b s_c |det K_{not S}| / L^3 with s_i = |det E_i| / prod_j |w_ij|.
/// K has a zero block in every row, so its 84 minors reduce to 81 products of one entry and a
/// 2 x 2 minor of one block, or sums of two triple products. Neither the centre of mass nor the
/// torque length enters K: they are in N_i and s_i, computed once per candidate.
class ThreeFingerVolumes {
 public:
  /// Narrowest cone the closed form serves: |det E_i| of its three unit edges at least this
  /// (mu >= ~6e-5 for three edges); narrower cones make E_i^-1 ill-conditioned and max_volume
  /// returns +infinity for them.
  static constexpr double kMinEdgeDeterminant = 1e-8;

  /// @param positions     #C x 3 contact points, metres (p_i).
  /// @param edge_wrenches 6 x 3#C primitive wrenches of the candidates, column 3 i + j = edge j
  ///                      of candidate i, as candidate_wrenches computes them with `options`:
  ///                      (l; (p_i - c) x l / L), l unit.
  /// @param options       the wrench options they were computed with (edges must be 3; L =
  ///                      torque_length, or 1 when 0).
  /// @throws std::invalid_argument when options.edges != 3 or the shapes disagree (values named).
  ThreeFingerVolumes(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                     const Eigen::Ref<const WrenchMatrix>& edge_wrenches, const WrenchOptions& options);

  int size() const { return static_cast<int>(factors_.cols()); }

  /// The largest |det| / prod |b_i| among the six-subsets of the 9 primitive wrenches of
  /// candidates a, b, c (exact up to rounding: relative error ~1e-13 against
  /// WrenchDeterminants::max_volume; 0 for aligned points). +infinity when one of the three
  /// cones is narrower than kMinEdgeDeterminant allows, so that a caller rejecting draws below
  /// a threshold with it falls back to the elimination.
  /// @param a, b, c candidate indices in [0, size()), distinct.
  double max_volume(int a, int b, int c) const;

  /// Whether the three fingers' primitive wrenches are force closure on their own (positively
  /// span R^6) from the same null space: lambda = K^T t over the squeeze magnitudes t gives every
  /// zero combination's edge coefficients, so they are closed exactly when some t makes all nine
  /// positive, i.e. when the three contacts can squeeze each other with every force strictly
  /// inside its cone. Decided by has_strictly_positive_dependency on K in [I | M] form (free
  /// coefficients: one edge per finger, the best-conditioned), ~250 flops where the elimination
  /// costs ~1,000; the same answer as NewForceClosureTest::first_fingers_closure up to the margins.
  /// @param a, b, c distinct candidate indices in [0, size()).
  /// @param margin  as for has_strictly_positive_dependency (>= 0).
  /// @return nullopt (undecided: use the elimination) for a cone narrower than the closed form
  ///         serves or (nearly) aligned points.
  std::optional<bool> force_closure(int a, int b, int c, double margin) const;

 private:
  // Per candidate one column: p_i (3), N_i E_i^-1 row-major (9), s_i / L (1; +infinity when the
  // cone is too narrow), so that one draw reads three contiguous columns.
  Eigen::Matrix<double, 13, Eigen::Dynamic> factors_;
};

}  // namespace gbc
