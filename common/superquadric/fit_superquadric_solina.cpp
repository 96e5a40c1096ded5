#include "superquadric/fit_superquadric_solina.h"

#include <chrono>

#include "superquadric/superquadric_least_squares.h"

namespace gbc {

SuperquadricFitResult fit_superquadric_solina(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                              const SolinaFitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SuperquadricFitResult result;
  result.points = static_cast<int>(points.rows());
  result.status = check_fit_points(points, options.min_points, options.flatness, result.message);
  if (result.status != SuperquadricFitStatus::kOk) return result;

  // Central moments: z on the axis of largest variance (the eigen solver sorts increasing).
  const PrincipalFrame frame = principal_frame(points);
  SuperquadricParameters start;
  start.rotation = frame.axes;
  start.translation = frame.centroid;
  const Eigen::MatrixXd local = (points.rowwise() - frame.centroid.transpose()) * frame.axes;
  const Eigen::Vector3d half = 0.5 * (local.colwise().maxCoeff() - local.colwise().minCoeff()).transpose();
  start.size = half.cwiseMax(1e-9);

  SuperquadricLeastSquaresOptions lm;
  lm.cost = SuperquadricCost::kSolinaInsideOutside;
  lm.loss = RobustLoss::kNone;
  lm.free_taper = true;
  lm.free_bend = true;
  lm.min_size = 1e-6 * half.maxCoeff();
  lm.max_iterations = options.max_iterations;
  lm.relative_tolerance = options.relative_tolerance;
  const Eigen::Matrix3Xd cloud = points.transpose();
  const SuperquadricLeastSquaresResult fit = refine_superquadric(cloud, start, lm);
  result.superquadric = Superquadric(fit.parameters);
  result.iterations = fit.iterations;
  result.starts = 1;
  result.converged = fit.converged;
  result.model = fit.parameters.k != 0.0 ? SuperquadricModel::kBent
                 : (fit.parameters.kx != 0.0 || fit.parameters.ky != 0.0) ? SuperquadricModel::kTapered
                                                                          : SuperquadricModel::kRigid;
  measure_fit(points, result);
  result.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace gbc
