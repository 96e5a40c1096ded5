#include "superquadric/superquadric.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "superquadric/superquadric_deformation.h"
#include "superquadric/superquadric_implicit.h"

namespace gbc {

namespace {

constexpr double kMinExponent = 0.1;
constexpr double kMaxExponent = 1.9;

// sign(v) |v|^e: the parametric form's signed power.
double beta(double x, double y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); }

double signed_power(double v, double e) {
  const double magnitude = std::pow(std::abs(v), e);
  return v < 0.0 ? -magnitude : magnitude;
}

}  // namespace

Superquadric::Superquadric() = default;

Superquadric::Superquadric(const SuperquadricParameters& parameters) : p_(parameters) {
  std::ostringstream bad;
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(p_.size(i)) && p_.size(i) > 0.0)) {
      bad << " a" << (i + 1) << " = " << p_.size(i) << " (must be finite and > 0);";
    }
  }
  auto check_exponent = [&](const char* name, double e) {
    if (!(e >= kMinExponent && e <= kMaxExponent)) {
      bad << " " << name << " = " << e << " (must be in [" << kMinExponent << ", " << kMaxExponent
          << "]);";
    }
  };
  check_exponent("e1", p_.e1);
  check_exponent("e2", p_.e2);
  auto check_taper = [&](const char* name, double t) {
    if (!(std::abs(t) <= 1.0)) bad << " " << name << " = " << t << " (must be in [-1, 1]);";
  };
  check_taper("kx", p_.kx);
  check_taper("ky", p_.ky);
  if (!(std::isfinite(p_.k) && p_.k >= 0.0)) {
    bad << " k = " << p_.k << " (bending curvature must be finite and >= 0);";
  }
  if (!std::isfinite(p_.alpha)) bad << " alpha = " << p_.alpha << " (must be finite);";
  if (!p_.translation.allFinite()) {
    bad << " translation = (" << p_.translation.transpose() << ") (must be finite);";
  }
  const double orthonormality =
      p_.rotation.allFinite()
          ? (p_.rotation.transpose() * p_.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff()
          : INFINITY;
  if (!(orthonormality <= 1e-6) || !(std::abs(p_.rotation.determinant() - 1.0) <= 1e-6)) {
    bad << " rotation is not a proper rotation (|R^T R - I|max = " << orthonormality
        << ", det = " << p_.rotation.determinant() << ");";
  }
  const std::string problems = bad.str();
  if (!problems.empty()) {
    throw std::invalid_argument("Superquadric:" + problems.substr(0, problems.size() - 1));
  }
}

Eigen::Isometry3d Superquadric::pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = p_.rotation;
  pose.translation() = p_.translation;
  return pose;
}

double Superquadric::canonical_radial_scale(const Eigen::Vector3d& c) const {
  const double u = std::abs(c.x()) / p_.size.x();
  const double v = std::abs(c.y()) / p_.size.y();
  const double w = std::abs(c.z()) / p_.size.z();
  const double s = std::max({u, v, w});
  if (s == 0.0) return 0.0;
  // f is homogeneous of degree 2/e1, so f(c)^(e1/2) = s * f(c/s)^(e1/2); after the division every
  // ratio is <= 1 and f(c/s) <= 2^(e2/e1) + 1, so nothing overflows. Powers act on squares.
  const double us = u / s;
  const double vs = v / s;
  const double ws = w / s;
  // Exact fast paths for the common round exponents (spheres, cylinders): pow is the cost here.
  const double e1 = p_.e1;
  const double e2 = p_.e2;
  const double cross = e2 == 1.0 ? us * us + vs * vs
                                 : std::pow(us * us, 1.0 / e2) + std::pow(vs * vs, 1.0 / e2);
  const double xy = e2 == e1 ? cross : std::pow(cross, e2 / e1);
  const double f = xy + (e1 == 1.0 ? ws * ws : std::pow(ws * ws, 1.0 / e1));
  return s * (e1 == 1.0 ? std::sqrt(f) : std::pow(f, 0.5 * e1));
}

Eigen::Vector3d Superquadric::world_to_canonical(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d local = p_.rotation.transpose() * (p_world - p_.translation);
  return invert_tapering(invert_bending(local, p_.k, p_.alpha), p_.kx, p_.ky, p_.size.z());
}

Eigen::Vector3d Superquadric::canonical_to_world(const Eigen::Vector3d& c) const {
  const Eigen::Vector3d local =
      apply_bending(apply_tapering(c, p_.kx, p_.ky, p_.size.z()), p_.k, p_.alpha);
  return p_.rotation * local + p_.translation;
}

double Superquadric::radial_scale(const Eigen::Vector3d& p_world) const {
  return canonical_radial_scale(world_to_canonical(p_world));
}

double Superquadric::inside_outside(const Eigen::Vector3d& p_world) const {
  const double scale = radial_scale(p_world);
  return scale * scale;
}

Eigen::Vector3d Superquadric::canonical_surface_point(double eta, double omega) const {
  const double ce = signed_power(std::cos(eta), p_.e1);
  return {p_.size.x() * ce * signed_power(std::cos(omega), p_.e2),
          p_.size.y() * ce * signed_power(std::sin(omega), p_.e2),
          p_.size.z() * signed_power(std::sin(eta), p_.e1)};
}

Eigen::Vector3d Superquadric::surface_point(double eta, double omega) const {
  return canonical_to_world(canonical_surface_point(eta, omega));
}

Eigen::Vector3d Superquadric::inside_outside_gradient(const Eigen::Vector3d& p_world) const {
  using J = Jet<3>;
  const Eigen::Vector3d d = p_.rotation.transpose() * (p_world - p_.translation);
  const Eigen::Matrix3d rt = p_.rotation.transpose();
  // local = R^T (p - t): seed the world coordinates and carry d local / d world = R^T.
  J x(d.x()), y(d.y()), z(d.z());
  x.v = rt.row(0).transpose();
  y.v = rt.row(1).transpose();
  z.v = rt.row(2).transpose();
  implicit::Shape<J> s{p_.size.x(), p_.size.y(), p_.size.z(), p_.e1, p_.e2, p_.kx, p_.ky, p_.k, p_.alpha};
  s.taper = p_.kx != 0.0 || p_.ky != 0.0;
  s.bend = p_.k != 0.0;
  implicit::local_to_canonical(x, y, z, s);
  const J scale = implicit::canonical_radial_scale(x, y, z, s);
  if (scale.a == 0.0 || !scale.v.allFinite()) return Eigen::Vector3d::Zero();
  return 2.0 * scale.a * scale.v;  // F = scale^2
}

double Superquadric::radial_distance(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d c = world_to_canonical(p_world);
  const double scale = canonical_radial_scale(c);
  if (scale == 0.0) return -p_.size.minCoeff();
  const double length = (p_world - canonical_to_world(c / scale)).norm();
  return scale >= 1.0 ? length : -length;
}

double Superquadric::volume() const {
  const double e1 = p_.e1;
  const double e2 = p_.e2;
  const double rigid = 2.0 * p_.size.prod() * e1 * e2 * beta(0.5 * e1 + 1.0, e1) * beta(0.5 * e2, 0.5 * e2);
  const double m2 = beta(1.5 * e1, e1 + 1.0) / beta(0.5 * e1, e1 + 1.0);
  return rigid * (1.0 + p_.kx * p_.ky * m2);
}

}  // namespace gbc
