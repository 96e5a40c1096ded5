#pragma once

#include <string>

#include <Eigen/Core>

#include "superquadric/superquadric.h"
#include "superquadric/superquadric_shape.h"

namespace gbc {

/// Why a superquadric fit gave (or did not give) an answer.
enum class SuperquadricFitStatus {
  kOk,              ///< a superquadric was fitted (see `converged` for the optimiser's own verdict)
  kTooFewPoints,    ///< fewer points than the options' min_points
  kCollinearPoints, ///< the points lie on a line (second principal extent ~ 0)
  kCoplanarPoints,  ///< the points lie on a plane (third principal extent ~ 0)
};

/// "ok", "too_few_points", "collinear_points", "coplanar_points".
std::string to_string(SuperquadricFitStatus status);

/// Which model the fitter kept (staged freeing of deformations).
enum class SuperquadricModel {
  kRigid,     ///< a1..a3, e1, e2, pose
  kTapered,   ///< + kx, ky
  kBent,      ///< + k, alpha (and tapering)
};

/// "rigid", "tapered", "bent".
std::string to_string(SuperquadricModel model);

/// The outcome of a superquadric fit (gbc's fitter and baseline B1 alike).
struct SuperquadricFitResult {
  SuperquadricFitStatus status = SuperquadricFitStatus::kOk;
  std::string message;              ///< one sentence when status != kOk
  Superquadric superquadric;        ///< the fit (the unit sphere when status != kOk)
  SuperquadricShape shape = SuperquadricShape::kEllipsoid;  ///< classify_shape of the fit
  SuperquadricModel model = SuperquadricModel::kRigid;      ///< deformations kept
  double residual = 0.0;            ///< RMS of Superquadric::radial_distance over all points, m
  double median_residual = 0.0;     ///< median |radial_distance|, m (robust to outliers)
  double inlier_fraction = 1.0;     ///< share of points with |radial_distance| <= 3 x 1.4826 x median
  int iterations = 0;               ///< LM iterations summed over every start and stage
  int starts = 0;                   ///< LM runs (starts, switched candidates, stages)
  bool converged = false;           ///< the final LM run stopped on its tolerance
  double milliseconds = 0.0;        ///< wall time of the fit
  int points = 0;                   ///< points given
  double noise = 0.0;               ///< the points' noise sigma about their surface as the fitter estimated it, m (0: not estimated)
};

/// Fills residual, median_residual, inlier_fraction and shape of `result` from its
/// superquadric and the points (n x 3, m).
void measure_fit(const Eigen::Ref<const Eigen::MatrixXd>& points, SuperquadricFitResult& result);

/// Checks the points before a fit: too few (< min_points), collinear or coplanar (a principal
/// extent below `flatness` times the largest) give that status with a message; kOk otherwise.
/// @param points n x 3, m.
/// @throws std::invalid_argument if points has not 3 columns or holds a non-finite value
///         (the message gives the first offending row).
SuperquadricFitStatus check_fit_points(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                       int min_points, double flatness, std::string& message);

/// Centroid and principal axes of a point set (central moments, thesis 3.5.2 after Solina &
/// Bajcsy): axes are the columns of `axes`, sorted by increasing variance, right-handed.
struct PrincipalFrame {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< m
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns: unit axes, increasing variance
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();  ///< along the axes, m^2
};

/// @param points n x 3 (n >= 1), m.
PrincipalFrame principal_frame(const Eigen::Ref<const Eigen::MatrixXd>& points);

}  // namespace gbc
