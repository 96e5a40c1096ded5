#pragma once

#include <Eigen/Core>

#include "superquadric/superquadric.h"

namespace gbc {

/// The per-point residual a superquadric fit minimises.
enum class SuperquadricCost {
  /// |c| (1 - F^(-1/2)) in canonical coordinates c: the radial distance of EMS (Liu et al.,
  /// CVPR 2022) and of Jaklic et al. 2000, 5.2; metres, uniform in scale and in e1.
  kRadialDistance,
  /// sqrt(a1 a2 a3) (F - 1) with F = f^e1: Solina & Bajcsy 1990 as in thesis eqs. 3.8-3.9,
  /// the volume factor favouring the smallest superquadric.
  kSolinaInsideOutside,
};

/// Robust weighting of the residuals (iteratively reweighted least squares inside LM).
enum class RobustLoss {
  kNone,    ///< plain least squares
  kHuber,   ///< quadratic up to the scale c, linear beyond
  kCauchy,  ///< rho = c^2/2 log(1 + (r/c)^2): outliers far beyond c weigh almost nothing
};

/// Options of refine_superquadric: which parameters move, the cost, and stopping rules.
struct SuperquadricLeastSquaresOptions {
  SuperquadricCost cost = SuperquadricCost::kRadialDistance;  ///< residual per point
  RobustLoss loss = RobustLoss::kNone;  ///< outlier weighting
  double robust_scale_factor = 2.5;     ///< c = factor x 1.4826 x median |r| (re-estimated every iteration)
  double min_robust_scale = 0.0;        ///< floor on c, m (keeps noiseless fits from over-trimming)
  bool free_size = true;      ///< a1, a2, a3 move
  bool free_exponents = true; ///< e1, e2 move
  bool free_pose = true;      ///< rotation and translation move
  bool free_taper = false;    ///< kx, ky move
  bool free_bend = false;     ///< k and alpha move (k may cross 0; the result is normalised to k >= 0)
  double min_size = 1e-6;     ///< lower bound on a1..a3, m
  double max_bend_angle = 2.0;  ///< bound on |k| a3, rad (the mug handle of shapes/ has pi/2)
  double max_bend_extent = 0.95; ///< bound on |k| max(a1, a2): the bend stays one-to-one
  int max_iterations = 100;   ///< LM iterations (one Jacobian each)
  double relative_tolerance = 1e-9;  ///< stop when an accepted step lowers the cost by less than this fraction
};

/// Outcome of refine_superquadric.
struct SuperquadricLeastSquaresResult {
  SuperquadricParameters parameters;  ///< final parameters, normalised (k >= 0, alpha in (-pi, pi])
  double cost = 0.0;        ///< final sum of rho(r_i) (plain: 0.5 sum r_i^2) at the final scale
  double robust_scale = 0.0;  ///< the final c of the robust loss, m (0 without one)
  int iterations = 0;       ///< LM iterations run
  bool converged = false;   ///< stopped by the tolerance (or no descent left), not by max_iterations
};

/// Levenberg-Marquardt (Marquardt's diagonal scaling) on the superquadric residuals with an
/// exact Jacobian by forward-mode differentiation (Jet<N>). Rotation moves by a rotation vector
/// composed on the right of the current rotation and folded in after each accepted step (no
/// Euler-angle singularities); bounds (e in [0.1, 1.9], |kx|, |ky| <= 1, sizes >= min_size,
/// the bend limits) are enforced by projecting each trial step.
///
/// @param points 3 x n world points, m.
/// @param start  starting parameters (k may be any sign; need not pass Superquadric's checks
///               for k; everything else must).
/// @throws std::invalid_argument if points is empty.
SuperquadricLeastSquaresResult refine_superquadric(const Eigen::Matrix3Xd& points,
                                                   const SuperquadricParameters& start,
                                                   const SuperquadricLeastSquaresOptions& options);

/// The residuals of `parameters` for every point (the same cost as refine_superquadric; k may
/// be negative), n values.
Eigen::VectorXd superquadric_residuals(const Eigen::Matrix3Xd& points,
                                       const SuperquadricParameters& parameters,
                                       SuperquadricCost cost);

}  // namespace gbc
