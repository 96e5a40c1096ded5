#include "superquadric/superquadric_deformation.h"

#include <cmath>

namespace gbc {

namespace {
// Smallest tapering factor used when inverting; see invert_tapering.
constexpr double kMinTaperFactor = 1e-12;
}  // namespace

Eigen::Vector3d apply_tapering(const Eigen::Vector3d& p, double kx, double ky, double a3) {
  const double t = p.z() / a3;
  return {(kx * t + 1.0) * p.x(), (ky * t + 1.0) * p.y(), p.z()};
}

Eigen::Vector3d invert_tapering(const Eigen::Vector3d& p, double kx, double ky, double a3) {
  const double t = p.z() / a3;
  const double fx = std::max(kx * t + 1.0, kMinTaperFactor);
  const double fy = std::max(ky * t + 1.0, kMinTaperFactor);
  return {p.x() / fx, p.y() / fy, p.z()};
}

Eigen::Vector3d apply_bending(const Eigen::Vector3d& p, double k, double alpha) {
  if (k == 0.0) return p;
  const double ca = std::cos(alpha);
  const double sa = std::sin(alpha);
  const double r = p.x() * ca + p.y() * sa;
  const double gamma = k * p.z();
  // R - r = (1/k - r)(1 - cos gamma) and Z = (1/k - r) sin gamma, with 1 - cos = 2 sin^2(gamma/2)
  // so that small k loses no digits.
  const double one_minus_kr = 1.0 - k * r;
  const double half_sin = std::sin(0.5 * gamma);
  const double shift = one_minus_kr * 2.0 * half_sin * half_sin / k;
  const double z = one_minus_kr * std::sin(gamma) / k;
  return {p.x() + ca * shift, p.y() + sa * shift, z};
}

Eigen::Vector3d invert_bending(const Eigen::Vector3d& p, double k, double alpha) {
  if (k == 0.0) return p;
  const double ca = std::cos(alpha);
  const double sa = std::sin(alpha);
  const double big_r = p.x() * ca + p.y() * sa;
  const double kz = k * p.z();
  const double one_minus_kR = 1.0 - k * big_r;
  const double q = std::hypot(kz, one_minus_kR);  // k * distance to the bending centre
  // r = (1 - q) / k rewritten as (1 - q^2) / (k (1 + q)) = (2R - k (R^2 + Z^2)) / (1 + q).
  const double r = (2.0 * big_r - k * (big_r * big_r + p.z() * p.z())) / (1.0 + q);
  const double gamma = std::atan2(kz, one_minus_kR);
  const double shift = big_r - r;
  return {p.x() - ca * shift, p.y() - sa * shift, gamma / k};
}

}  // namespace gbc
