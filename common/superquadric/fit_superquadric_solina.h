#pragma once

#include <Eigen/Core>

#include "superquadric/superquadric_fit_result.h"

namespace gbc {

/// Options of baseline B1.
struct SolinaFitOptions {
  int min_points = 15;          ///< fewer points give kTooFewPoints
  double flatness = 1e-3;       ///< degenerate-point threshold, as SuperquadricFitOptions::flatness
  int max_iterations = 200;     ///< LM iterations
  double relative_tolerance = 1e-9;  ///< LM stops when a step gains less than this fraction
};

/// Baseline B1: superquadric recovery as the thesis did it (3.5.2, after Solina & Bajcsy
/// 1990): one Levenberg-Marquardt run on sum (sqrt(a1 a2 a3) (F - 1))^2 (eqs. 3.8-3.9 with the
/// volume factor; F = f^e1), all 15 parameters free from the start, pose from the central
/// moments (z on the axis of largest variance, origin at the centroid), sizes from the
/// bounding box in that frame, shape an undeformed ellipsoid (e1 = e2 = 1, no tapering or
/// bending). No restarts, no robust weighting. The same Jacobian machinery as gbc's fitter, so
/// timings compare strategies, not implementations.
///
/// @param points n x 3 world points, m.
/// @throws std::invalid_argument if points is not n x 3 or holds a non-finite value.
SuperquadricFitResult fit_superquadric_solina(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                              const SolinaFitOptions& options = {});

}  // namespace gbc
