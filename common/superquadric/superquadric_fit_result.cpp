#include "superquadric/superquadric_fit_result.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

namespace gbc {

std::string to_string(SuperquadricFitStatus status) {
  switch (status) {
    case SuperquadricFitStatus::kOk: return "ok";
    case SuperquadricFitStatus::kTooFewPoints: return "too_few_points";
    case SuperquadricFitStatus::kCollinearPoints: return "collinear_points";
    case SuperquadricFitStatus::kCoplanarPoints: return "coplanar_points";
  }
  return "unknown";
}

std::string to_string(SuperquadricModel model) {
  switch (model) {
    case SuperquadricModel::kRigid: return "rigid";
    case SuperquadricModel::kTapered: return "tapered";
    case SuperquadricModel::kBent: return "bent";
  }
  return "unknown";
}

void measure_fit(const Eigen::Ref<const Eigen::MatrixXd>& points, SuperquadricFitResult& result) {
  const Eigen::Index n = points.rows();
  result.points = static_cast<int>(n);
  result.shape = classify_shape(result.superquadric);
  if (n == 0) return;
  std::vector<double> a(static_cast<size_t>(n));
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = result.superquadric.radial_distance(points.row(i).transpose());
    sum += d * d;
    a[static_cast<size_t>(i)] = std::abs(d);
  }
  result.residual = std::sqrt(sum / static_cast<double>(n));
  std::vector<double> sorted = a;
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  result.median_residual = *mid;
  const double cut = 3.0 * 1.4826 * result.median_residual;
  const auto inliers = std::count_if(a.begin(), a.end(), [&](double v) { return v <= cut; });
  result.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(n);
}

SuperquadricFitStatus check_fit_points(const Eigen::Ref<const Eigen::MatrixXd>& points, int min_points,
                                       double flatness, std::string& message) {
  if (points.cols() != 3) {
    throw std::invalid_argument("superquadric fit: points must be n x 3; got " +
                                std::to_string(points.rows()) + " x " + std::to_string(points.cols()));
  }
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!points.row(i).allFinite()) {
      std::ostringstream msg;
      msg << "superquadric fit: point " << i << " is not finite (" << points.row(i) << ")";
      throw std::invalid_argument(msg.str());
    }
  }
  if (points.rows() < min_points) {
    message = "only " + std::to_string(points.rows()) + " points; a superquadric fit needs at least " +
              std::to_string(min_points);
    return SuperquadricFitStatus::kTooFewPoints;
  }
  const PrincipalFrame frame = principal_frame(points);
  const Eigen::Vector3d extent = frame.variances.cwiseMax(0.0).cwiseSqrt();
  if (!(extent(2) > 0.0) || extent(1) <= flatness * extent(2)) {
    message = "the points are collinear (principal extents " + std::to_string(extent(0)) + ", " +
              std::to_string(extent(1)) + ", " + std::to_string(extent(2)) + " m)";
    return SuperquadricFitStatus::kCollinearPoints;
  }
  if (extent(0) <= flatness * extent(2)) {
    message = "the points are coplanar (principal extents " + std::to_string(extent(0)) + ", " +
              std::to_string(extent(1)) + ", " + std::to_string(extent(2)) + " m)";
    return SuperquadricFitStatus::kCoplanarPoints;
  }
  return SuperquadricFitStatus::kOk;
}

PrincipalFrame principal_frame(const Eigen::Ref<const Eigen::MatrixXd>& points) {
  PrincipalFrame frame;
  const Eigen::Index n = points.rows();
  if (n == 0) return frame;
  frame.centroid = points.colwise().mean().transpose();
  const Eigen::MatrixXd centred = points.rowwise() - frame.centroid.transpose();
  const Eigen::Matrix3d cov = centred.transpose() * centred / static_cast<double>(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  frame.axes = eig.eigenvectors();
  frame.variances = eig.eigenvalues();
  if (frame.axes.determinant() < 0.0) frame.axes.col(0) = -frame.axes.col(0);
  return frame;
}

}  // namespace gbc
