#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "grasp/contact_wrenches.h"

namespace gbc {

/// Six linearly independent wrenches chosen among the primitive wrenches of the first n-1
/// fingers (thesis prop. 20: three non-aligned contacts always contain such a basis), kept
/// factorised so that testing a candidate wrench costs one 6 x 6 matrix-vector product (prop. 21).
struct WrenchBasis {
  std::array<int, 6> columns{};                               ///< column indices into the n-1 fingers' wrench matrix, increasing
  Eigen::Matrix<double, 6, 6> matrix = Eigen::Matrix<double, 6, 6>::Zero();   ///< B = those columns
  Eigen::Matrix<double, 6, 6> inverse = Eigen::Matrix<double, 6, 6>::Zero();  ///< B^-1
  double determinant = 0.0;     ///< det B
  double hadamard_ratio = 0.0;  ///< |det B| / prod |b_i| in [0, 1]: 1 orthogonal, 0 singular (conditioning)
  double simplex_volume = 0.0;  ///< eq. 4.29 as printed: |det B| beta / h_max^6, 1 for a regular simplex (simplex_quality)
  double quality = 0.0;         ///< the score selected by WrenchBasisOptions::measure (hadamard_ratio or simplex_volume)
};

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
  double min_hadamard_ratio = 1e-6;  ///< bases with |det| / prod |b_i| at or below this are treated as rank-deficient
  int max_bases = 0;                 ///< keep at most this many (highest quality first); 0: all
  BasisQuality measure = BasisQuality::kNormalisedVolume;  ///< score that ranks the bases and gives quality(L)
};

/// Enumerates every 6-subset of the columns (C(k, 6): 84 for 3 fingers x 3 edges), keeps those of
/// rank 6 (Hadamard ratio above the threshold), factorises each once, and sorts them by
/// decreasing quality (options.measure; front() is the thesis' Best_Basis, 5.2.2).
/// @param wrenches 6 x k primitive wrenches of the first n-1 fingers (k >= 6 for any result).
/// @param options  rank threshold and cap.
/// @return the bases, best first; empty when the wrenches do not span R^6 (e.g. three aligned
///         contacts, prop. 18).
std::vector<WrenchBasis> enumerate_wrench_bases(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                                const WrenchBasisOptions& options = {});

/// quality(L) of 4.5.2: the best basis quality, 0 when there is no basis.
double basis_set_quality(const std::vector<WrenchBasis>& bases);

}  // namespace gbc
