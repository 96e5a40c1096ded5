#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "grasp/contact_wrenches.h"

namespace gbc {

/// Index tables for k wrench columns, built once per k and shared (read-only, thread-safe). They
/// index POSITIONS 0..k-1: WrenchDeterminants puts its six pivot columns at positions 0..5 and
/// the other k - 6 columns after them, so that the matrix reads [I | M] in pivot coordinates and
/// every 6 x 6 determinant is det(A) times a minor of the 6 x (k - 6) matrix M (Grassmann
/// duality): a 6-subset S of positions keeps the pivot rows A = S n {0..5} and the M columns
/// E = S \ {0..5}; with D = {0..5} \ A (|D| = |E| = t),
///     det(columns S) = det(A) * (-1)^(#pairs d in D, a in A with d < a) * det(M[D, E]).
struct WrenchCombinations {
  /// One term of a minor's expansion along its first row: sign * M(entry) * minor(sub).
  struct MinorTerm {
    int entry = 0;      ///< row * (k - 6) + column of M
    int sub = 0;        ///< index of the minor without that row and column
    double sign = 1.0;  ///< (-1)^(position of the column in the minor)
  };
  /// One term of a Cramer numerator det[T, x] = det(A) * sum sign * y(row) * minor, y = A^-1 x.
  struct FiveTerm {
    int row = 0;        ///< pivot row d
    int minor = 0;      ///< index of det(M[D \ d, E])
    double sign = 1.0;  ///< sign of the term
  };

  int k = 0;                                  ///< number of columns
  std::vector<std::array<int, 6>> sixes;      ///< rank -> 6-subset of positions, lexicographic
  std::vector<std::array<int, 6>> six_faces;  ///< per six: rank of the 5-subset without its i-th element
  std::vector<double> six_sign;               ///< per six: the sign above
  std::vector<int> six_minor;                 ///< per six: index of det(M[D, E]) among the minors
  std::vector<std::array<int, 5>> fives;      ///< rank -> 5-subset of positions, lexicographic
  /// Per five T, per position j not in T (increasing j): the six T u {j} and the sign s with
  /// det[T, w_j] = s * det(T u {j} in increasing order). k - 5 entries per five.
  std::vector<int> five_neighbour_six;
  std::vector<double> five_neighbour_sign;
  std::vector<int> five_term_begin;           ///< per five: first of its terms in five_terms (size C(k,5) + 1)
  std::vector<FiveTerm> five_terms;           ///< det[T, x] (x appended last) in pivot coordinates
  std::vector<int> minor_term_begin;          ///< per minor: first of its terms (size minors + 1); minor 0 is the empty minor, 1
  std::vector<MinorTerm> minor_terms;         ///< expansions, smaller minors first; a minor of size t has exactly t terms
  std::array<int, 8> minors_of_size{};        ///< minors of size t are [minors_of_size[t], minors_of_size[t + 1]); 0 past the largest size
  std::vector<int> minor_six;                 ///< per minor: the six whose determinant it gives (inverse of six_minor)
};

/// The shared tables for k columns (6 <= k <= 24: C(24, 6) = 134,596 six-subsets).
/// @throws std::invalid_argument for k outside [6, 24].
const WrenchCombinations& wrench_combinations(int k);

/// Largest k that wrench_combinations accepts.
constexpr int kMaxBasisColumns = 24;

/// The row operations of a Gauss-Jordan elimination of 6 rows: at step r, swap rows r and
/// swap[r], scale row r by factor[6 r + r], then subtract factor[6 r + i] times row r from every
/// other row i. Applied in order to a vector they multiply it by the inverse of the pivot columns.
struct RowOperations {
  std::array<int, 6> swap{};
  std::array<double, 36> factor{};
};

/// All 6 x 6 determinants of the unit-normalised columns U of a 6 x k wrench matrix W (every
/// 6-subset: |det U_S| = |det W_S| / prod |w_i| is the normalised volume, with the sign of
/// det W_S) and the Cramer numerators det[U_T, x] of a seventh wrench x for every 5-subset T, in
/// pivot coordinates: one Gauss-Jordan elimination with complete pivoting picks six
/// well-conditioned pivot columns A of U and gives M = A^-1 U_rest (and A^-1 as its row operations); every determinant is
/// then det(A) times one minor of the 6 x (k - 6) matrix M (~1,000 flops for k = 9, against
/// ~5,000 for Laplace expansions and ~20,000 for 84 LU factorisations), and a numerator is
/// linear in y = A^-1 x with at most k - 5 terms. Normalising changes no sign: the facet and
/// Cramer sign tests of NewForceClosureTest read the same answers. Indices are positions
/// (WrenchCombinations); column_index maps them back. Buffers are kept between calls, so
/// re-targeting to other wrenches of the same k does not allocate.
class WrenchDeterminants {
 public:
  /// Factorises `wrenches` (6 x k, 6 <= k <= 24) and computes every determinant.
  /// @throws std::invalid_argument for k outside [6, 24].
  void reset(const Eigen::Ref<const WrenchMatrix>& wrenches);

  const WrenchCombinations& tables() const { return *tables_; }
  int columns() const { return tables_ ? tables_->k : 0; }
  /// False for rank < 6 (an exactly zero pivot) or a zero column: every determinant is then 0.
  bool full_rank() const { return full_rank_; }
  /// Index into the wrenches given to reset of the column at `position`.
  int column_index(int position) const { return order_[static_cast<std::size_t>(position)]; }
  /// The wrench at `position` (not normalised).
  Wrench column(int position) const { return w_.col(column_index(position)); }
  /// |w| of the wrench at `position`.
  double norm(int position) const { return norm_[static_cast<std::size_t>(column_index(position))]; }
  /// Row scales of the wrenches: the largest force norm and the largest torque norm (wrench_basis.h).
  double force_scale() const {
    if (!rank_factors_ready_) compute_rank_factors();
    return force_scale_;
  }
  double torque_scale() const {
    if (!rank_factors_ready_) compute_rank_factors();
    return torque_scale_;
  }
  /// |w| / |D w| for the wrench at `position`, D = diag(1/F x 3, 1/T x 3): the relative rank ratio
  /// of a six is |determinant(s)| * prod of these / (F^3 T^3) (0 when a scale is 0).
  double rank_factor(int position) const {
    if (!rank_factors_ready_) compute_rank_factors();
    return rank_factor_[static_cast<std::size_t>(column_index(position))];
  }
  const WrenchMatrix& wrenches() const { return w_; }
  /// det of the unit-normalised columns at the positions of six s, in position order.
  double determinant(int s) const {
    if (!determinants_ready_) compute_determinants();
    return det_[static_cast<std::size_t>(s)];
  }
  const std::vector<double>& determinants() const {
    if (!determinants_ready_) compute_determinants();
    return det_;
  }
  /// A bound >= every |determinant(s)|, from the elimination alone (no minor computed yet):
  /// |det A| prod_e max(1, |m_e|) over the columns m_e of M. Within ~2x of max_volume() on the
  /// sphere (median 1.8x): it rejects about half of the draws below a quality threshold for the
  /// price of 18 flops.
  double volume_bound() const { return volume_bound_; }
  /// The largest |determinant(s)| (the best normalised volume) and a six that has it (-1 if
  /// none), from the minors (the 84 signed determinants are not needed for it).
  double max_volume() const {
    if (!minors_ready_) compute_minors();
    return max_volume_;
  }
  int max_volume_six() const {
    if (!minors_ready_) compute_minors();
    return max_volume_six_;
  }
  /// How many other sixes have exactly that volume (ties need the column order).
  int max_volume_ties() const {
    if (!minors_ready_) compute_minors();
    return max_volume_ties_;
  }
  /// The wrench columns of six s in increasing column order, and the sign with
  /// det(those columns) = sign * (a positive number) * determinant(s).
  std::array<int, 6> six_columns(int s, double* sign = nullptr) const;

  /// M = A^-1 U_rest, 6 x (k - 6): the non-pivot unit wrenches in pivot coordinates, positions 6..k-1.
  Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>> pivot_complement() const {
    return {m_.data(), 6, columns() - 6};
  }
  /// y = A^-1 x: numerators are linear in it (five_coefficients). The first call applies the
  /// elimination's row operations to x; later ones multiply by A^-1, formed from them at the
  /// second call. Zero when the wrenches have rank < 6.
  Wrench pivot_coordinates(const Wrench& x) const;
  /// det[U_T, x] for every five T (x the last column) from y = pivot_coordinates(x), into `out`.
  void numerators_from(const Wrench& y, std::vector<double>& out) const;
  /// det[U_T, x] for every five T, into `out` (resized to C(k, 5)).
  void numerators(const Wrench& x, std::vector<double>& out) const { numerators_from(pivot_coordinates(x), out); }
  /// det[U_T, x] = sum_i coefficient_i * y(row_i) for five T; returns the number of terms (<= 6).
  int five_coefficients(int five, std::array<int, 6>& rows, std::array<double, 6>& coefficients) const;

 private:
  void compute_minors() const;        // minors_ and max_volume_* (lazily: a rejected draw may need neither)
  void compute_determinants() const;  // det_
  void compute_rank_factors() const;  // force_scale_, torque_scale_, rank_factor_

  const WrenchCombinations* tables_ = nullptr;
  WrenchMatrix w_;
  std::vector<int> order_;           // position -> column
  std::vector<double> norm_;         // per column: |w|
  mutable std::vector<double> rank_factor_;  // per column: |w| / |D w|
  mutable double force_scale_ = 0.0, torque_scale_ = 0.0;
  mutable bool rank_factors_ready_ = false;
  RowOperations ops_;                // the elimination's steps: A^-1 = their product
  mutable int coordinate_calls_ = 0;  // pivot_coordinates calls since reset
  mutable bool inverse_ready_ = false;
  mutable Eigen::Matrix<double, 6, 6> inverse_ = Eigen::Matrix<double, 6, 6>::Zero();  // A^-1 (from the second call on)
  double pivot_det_ = 0.0;           // det(A)
  bool full_rank_ = false;
  double volume_bound_ = 0.0;
  mutable bool minors_ready_ = false;
  mutable bool determinants_ready_ = false;
  mutable double max_volume_ = 0.0;
  mutable int max_volume_six_ = -1;
  mutable int max_volume_ties_ = 0;
  std::vector<double> work_;         // 6 x k elimination array, row-major
  std::vector<double> m_;            // M, 6 x (k - 6), row-major
  mutable std::vector<double> minors_;  // every minor of M
  mutable std::vector<double> det_;     // per six
};

}  // namespace gbc
