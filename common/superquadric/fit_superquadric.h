#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "superquadric/superquadric_fit_result.h"
#include "superquadric/superquadric_least_squares.h"

namespace gbc {

/// Options of fit_superquadric (gbc's fitter). Defaults are the benchmarked configuration.
struct SuperquadricFitOptions {
  int min_points = 15;            ///< fewer points give kTooFewPoints
  double flatness = 1e-3;         ///< a principal extent below this x the largest is degenerate (collinear / coplanar)
  int exploration_points = 200;   ///< points (a fixed-seed subsample) for the starts and the stages; <= 0: all
  int refine_points = 1000;       ///< points of the final refinement (a superset of the exploration ones); <= 0: all
  int max_iterations = 30;        ///< LM iterations per exploration run
  int refine_iterations = 30;     ///< LM iterations of the final run
  int race_iterations = 6;        ///< > 0: every start runs this many iterations, then only the best go on (2 rigid, 1 tapered per axis, 2 bent)
  int bend_axes = 1;              ///< bending is tried on this many axis choices (best tapered/rigid scores first), 1-3
  double arc_gamma = 0.6;         ///< a parabola bend estimate beyond this angle (rad) adds a start from a fitted circle
  bool switch_candidates = true;  ///< also try the e2-dual of the best rigid start (Liu et al., CVPR 2022)
  /// A rigid result has z on the points' symmetry axis (the principal axis whose extent stands
  /// out: a stick's long one, a disc's short one) if that fit's trimmed residual is within this
  /// fraction of the best rigid fit's, or at the noise floor: one shape, one parametrisation; < 0: off.
  double symmetry_axis_tolerance = 0.25;
  bool fit_tapering = true;       ///< stage 2: free kx, ky
  bool fit_bending = true;        ///< stage 3: free k, alpha (with tapering)
  double min_relative_gain = 0.15;  ///< a deformation is kept only if it lowers the trimmed residual by >= this fraction ...
  double min_absolute_gain = 2e-4;  ///< ... and by >= this fraction of the bounding-box diagonal (noise-free ties)
  double trim_fraction = 0.75;    ///< the trimmed residual: mean |r| of this share of the best-fitting points
  RobustLoss loss = RobustLoss::kCauchy;  ///< outlier weighting in every LM run
  double robust_scale_factor = 2.5;  ///< c = factor x 1.4826 x median |r|
  /// Skip the deformation stages once the kept model's trimmed residual is at most this times
  /// the points' estimated noise sigma (a quadric fitted to each of noise_queries points'
  /// noise_neighbours nearest neighbours); <= 0: never skip.
  double noise_floor_factor = 0.45;
  int noise_queries = 100;        ///< points whose local noise is measured (of the refinement points)
  int noise_neighbours = 16;      ///< neighbours of each in the local quadric fit
  std::uint32_t seed = 1;         ///< subsample seed (the fit is deterministic for a given seed)
};

/// gbc's superquadric fitter: what it takes to beat the plain Solina fit (B1).
///
/// 1. Starts from central moments (thesis 3.5.2) with the superquadric z axis on each of the
///    three principal axes in turn; centre and sizes from the 2-98 % percentile box in that
///    frame (robust to outliers, and centred on the box rather than the centroid for partial
///    views); shape an ellipsoid.
/// 2. Minimises the radial distance |c| (1 - F^(-1/2)) (EMS, Liu et al. CVPR 2022; Jaklic et
///    al. 2000), which unlike F - 1 is a length, not biased towards small e1 or small parts,
///    with Cauchy IRLS weights against outliers, by Levenberg-Marquardt with exact
///    forward-mode Jacobians (refine_superquadric).
/// 3. Candidate switching: the best rigid fit's e2-dual (turned 45 degrees about z, e2 -> 2 - e2,
///    a1, a2 scaled by 2^((1 - e2)/2)) is refitted and kept if better: it escapes the
///    square-versus-diamond local minimum. Axis permutations are covered by the three starts.
/// 3b. Canonical axis: a thin tube cut open at both ends (a glass stem between foot and bowl)
///    is matched as well by a long round-ended body lying across z (length in a1) as by a
///    cylinder along z, and which of the three starts wins depends on the points; the
///    classifier's code then puts the same stick in two distant places. If the kept model is
///    rigid, it is the best fit with z on the symmetry axis (that start is run to the end if it
///    lost the race) when its trimmed residual is within symmetry_axis_tolerance of the best or
///    at the noise floor (5.): the generator's and the thesis' form. The deformation stages
///    still start from, and are judged against, the best rigid fit.
/// 4. Staged freeing on each of the three axis choices: tapering (kx, ky), then bending with
///    tapering on the bend_axes best ones, from straight (k = 0, free to cross 0) and from a
///    parabola fitted to the points' lateral offset against z (k, alpha, arc middle), plus one
///    bent start from the moments (z on the longest axis). Tapering starts from the best rigid
///    fit relabelled and from the moment start (a cone's rigid fit is often a pinched bicone). A deformation is kept only if the trimmed mean residual
///    drops by min_relative_gain and min_absolute_gain x diagonal: the simplest model that fits.
/// 5. Early exit at the noise floor: the points' noise sigma is estimated from local quadric
///    fits (result.noise); once the kept model's trimmed residual is at most noise_floor_factor
///    x sigma (calibrated on bench_fit: rigid fits of rigid parts score 0.3-0.45 sigma, fits that
///    a deformation improves 0.45 and up), the remaining deformation stages are skipped.
/// 6. Racing (race_iterations): every group of starts runs a few iterations, then only the best
///    run on. Strongly bent parts (parabola gamma > arc_gamma, e.g. a mug's C-shaped handle)
///    get one more bent start from a circle fitted to the points in the bending plane.
/// 7. The kept model is refined on refine_points points; result metrics use the true radial
///    distance over all points.
///
/// @param points n x 3 world points, m (a part's surface samples).
/// @throws std::invalid_argument if points is not n x 3 or holds a non-finite value.
/// Too few or degenerate points return a status (see SuperquadricFitStatus), not a throw.
SuperquadricFitResult fit_superquadric(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                       const SuperquadricFitOptions& options = {});

}  // namespace gbc
