#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "grasp/contact_wrenches.h"
#include "grasp/wrench_determinants.h"

namespace gbc {

/// Six linearly independent wrenches chosen among the primitive wrenches of the first n-1
/// fingers (thesis prop. 20: three non-aligned contacts always contain such a basis), kept
/// factorised so that testing a candidate wrench costs one 6 x 6 matrix-vector product (prop. 21).
struct WrenchBasis {
  std::array<int, 6> columns{};                               ///< column indices into the n-1 fingers' wrench matrix, increasing
  Eigen::Matrix<double, 6, 6> matrix = Eigen::Matrix<double, 6, 6>::Zero();   ///< B = those columns
  Eigen::Matrix<double, 6, 6> inverse = Eigen::Matrix<double, 6, 6>::Zero();  ///< B^-1
  double determinant = 0.0;     ///< det B
  double hadamard_ratio = 0.0;  ///< |det B| / prod |b_i| in [0, 1]: 1 orthogonal, 0 singular (in the wrenches' own units)
  double rank_ratio = 0.0;      ///< the same ratio after the force rows and the torque rows are rescaled (relative_hadamard_ratio): the rank test, independent of units and torque_length
  double simplex_volume = 0.0;  ///< eq. 4.29 as printed: |det B| beta / h_max^6, 1 for a regular simplex (simplex_quality)
  double quality = 0.0;         ///< the score selected by WrenchBasisOptions::measure (hadamard_ratio or simplex_volume)
};

/// Row scales of the relative rank test: the largest force norm |f_i| and the largest torque
/// norm |tau_i| among the columns of a wrench matrix.
struct WrenchRowScales {
  double force = 0.0;   ///< max_i |f_i|, in the wrenches' force unit (1 for primitive wrenches)
  double torque = 0.0;  ///< max_i |tau_i|, in their torque unit (m, or 1 with a torque length)
};

/// The row scales of `wrenches` (6 x k); zeros for k = 0.
WrenchRowScales wrench_row_scales(const Eigen::Ref<const WrenchMatrix>& wrenches);

/// Relative rank measure of six wrenches: the Hadamard ratio |det B'| / prod |b'_i| of B' = D B,
/// D = diag(1/F, 1/F, 1/F, 1/T, 1/T, 1/T) with (F, T) = scales. Changing the torque unit (metres
/// or millimetres, any torque_length) or the force unit multiplies the rows of B and the scales
/// alike, so this value, unlike the plain Hadamard ratio, does not change: a threshold on it is
/// relative to the wrenches' own magnitudes, not absolute. In [0, 1]; 0 when a scale is 0.
/// @param basis 6 x 6, columns are the wrenches; @param scales e.g. wrench_row_scales of the
///        wrenches the basis was taken from.
double relative_hadamard_ratio(const Eigen::Matrix<double, 6, 6>& basis, const WrenchRowScales& scales);

/// Eq. 4.29 quality of six wrenches: the 6-volume of the simplex (0, b_1, ..., b_6) over h_max^6,
/// h_max its longest edge (max of |b_i| and |b_i - b_j|), scaled by beta = 8 / sqrt(7) so that a
/// regular simplex scores 1 (its |det| is a^6 sqrt(7) / 8 for edge a; the 2-D analogue is eq. 4.28).
/// @param basis 6 x 6, columns are the wrenches.
/// @return |det| beta / h_max^6 in [0, 1] (0 for a zero matrix).
double simplex_quality(const Eigen::Matrix<double, 6, 6>& basis);

/// Which score ranks the bases and gives quality(L) (4.5.2).
///
/// The thesis calls quality(L) "the volume of the 6D wrench basis" and, in 2-D (4.5.2.1), the
/// tetrahedron of the NORMALISED wrenches and the origin; eq. 4.29 then divides by h_max^6. On the
/// thesis' own benchmark (762-vertex sphere, mu = 0.5, m = 3) eq. 4.29 as printed ranks 3-finger
/// locations against force closure: with thresholds at its 25/50/75/90 % quantiles the classic
/// solutions per location fall (302 -> 247) and new/classic falls (25.7 % -> 20.7 %), while table 5.4
/// has both rising (315 -> 419, 18.7 % -> 35.6 %). The reason: a regular simplex with the origin
/// needs all six wrenches within 60 degrees of each other, so h_max^6 rewards fingers bunched on
/// one side, whose positive cone is narrow. The volume of the unit-normalised wrenches
/// (|det| / prod |b_i|, 1 for an orthogonal basis, i.e. the well-conditioned bases) reproduces the
/// table (classic 302 -> 378, new/classic 25.7 % -> 38.5 %; bench_fc --sphere-triples 150 prints both).
enum class BasisQuality {
  kNormalisedVolume,  ///< |det| of the unit-normalised wrenches = hadamard_ratio, in [0, 1] (default: reproduces table 5.4)
  kSimplexVolume,     ///< eq. 4.29 as printed: |det| beta / h_max^6, in [0, 1], 1 for a regular simplex with the origin
};

/// Options of enumerate_wrench_bases.
struct WrenchBasisOptions {
  double min_hadamard_ratio = 1e-6;  ///< relative rank tolerance: bases whose rank_ratio (relative_hadamard_ratio, rows rescaled by the k wrenches' largest force and torque norms) is at or below this are treated as rank-deficient
  int max_bases = 0;                 ///< keep at most this many (highest quality first); 0: all
  BasisQuality measure = BasisQuality::kNormalisedVolume;  ///< score that ranks the bases and gives quality(L)
};

/// Enumerates every 6-subset of the columns (C(k, 6): 84 for 3 fingers x 3 edges), keeps those of
/// rank 6 (rank_ratio above options.min_hadamard_ratio, relative to the wrenches' own force and
/// torque magnitudes), factorises each, and sorts them by decreasing quality (options.measure,
/// ties in lexicographic column order; front() is the thesis' Best_Basis, 5.2.2).
/// @param wrenches 6 x k primitive wrenches of the first n-1 fingers (6 <= k <= 24 for any result).
/// @param options  rank threshold and cap.
/// @return the bases, best first; empty when the wrenches do not span R^6 (e.g. three aligned
///         contacts, prop. 18) or k < 6.
/// @throws std::invalid_argument for invalid options or k > 24 (C(k, 6) bases would not fit).
std::vector<WrenchBasis> enumerate_wrench_bases(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                                const WrenchBasisOptions& options = {});

/// quality(L) of 4.5.2: the best basis quality, 0 when there is no basis.
double basis_set_quality(const std::vector<WrenchBasis>& bases);

/// Scores of every 6-subset of a WrenchDeterminants, by which enumerate_wrench_bases and
/// NewForceClosureTest keep and rank bases.
struct SixSubsetScores {
  WrenchRowScales scales;          ///< row scales of the wrenches (wrench_row_scales)
  std::vector<double> rank_ratio;  ///< per six: relative_hadamard_ratio (the rank test)
  std::vector<double> hadamard;    ///< per six: |det| / prod |b_i| (normalised volume)
  std::vector<double> quality;     ///< per six: the selected measure (hadamard, or the eq. 4.29 simplex volume)
};

/// Fills `out` for every six of `d` (buffers reused). ~10 flops per six, ~60 more for kSimplexVolume.
void score_six_subsets(const WrenchDeterminants& d, BasisQuality measure, SixSubsetScores& out);

/// relative_hadamard_ratio of one six of `d` (what score_six_subsets gives it), without scoring the others.
double six_rank_ratio(const WrenchDeterminants& d, int six);

/// The factorised basis of six `six` of `d`, with the scores of `scores`.
WrenchBasis make_wrench_basis(const WrenchDeterminants& d, const SixSubsetScores& scores, int six);

/// B^-1 of a 6 x 6 matrix by Gauss-Jordan elimination with partial pivoting on a fixed array
/// (~430 flops, about 5x cheaper than Eigen's LU inverse at this size). For bases that passed the
/// rank test; a singular matrix gives non-finite entries.
Eigen::Matrix<double, 6, 6> invert_basis(const Eigen::Matrix<double, 6, 6>& basis);

}  // namespace gbc
