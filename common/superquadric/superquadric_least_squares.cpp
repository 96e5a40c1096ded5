#include "superquadric/superquadric_least_squares.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "superquadric/jet.h"
#include "superquadric/superquadric_implicit.h"

namespace gbc {
namespace {

// Layout of the working parameter vector.
constexpr int kA1 = 0, kE1 = 3, kE2 = 4, kKx = 5, kKy = 6, kK = 7, kAlpha = 8, kW = 9, kT = 12;
constexpr int kParams = 15;
using Vec = std::array<double, kParams>;

struct State {
  Vec x{};                                   // w (x[9..11]) is 0 between steps
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

State to_state(const SuperquadricParameters& p) {
  State s;
  s.x = {p.size.x(), p.size.y(), p.size.z(), p.e1, p.e2, p.kx, p.ky, p.k, p.alpha,
         0.0, 0.0, 0.0, p.translation.x(), p.translation.y(), p.translation.z()};
  s.rotation = p.rotation;
  return s;
}

SuperquadricParameters to_parameters(const State& s) {
  SuperquadricParameters p;
  p.size = {s.x[0], s.x[1], s.x[2]};
  p.e1 = s.x[kE1];
  p.e2 = s.x[kE2];
  p.kx = s.x[kKx];
  p.ky = s.x[kKy];
  p.k = s.x[kK];
  p.alpha = s.x[kAlpha];
  p.rotation = s.rotation;
  p.translation = {s.x[kT], s.x[kT + 1], s.x[kT + 2]};
  return p;
}

// Residual of one point given its frame coordinates (x, y, z) = R^T (p - t) as scalars of T.
template <class T>
T point_residual(T x, T y, T z, const implicit::Shape<T>& s, SuperquadricCost cost) {
  implicit::local_to_canonical(x, y, z, s);
  const T scale = implicit::canonical_radial_scale(x, y, z, s);
  if (cost == SuperquadricCost::kSolinaInsideOutside) {
    using std::sqrt;
    return sqrt(s.a1 * s.a2 * s.a3) * (scale * scale - 1.0);
  }
  if (value_of(scale) < 1e-12) return T(-std::min({value_of(s.a1), value_of(s.a2), value_of(s.a3)}));
  using std::sqrt;
  const T length = sqrt(x * x + y * y + z * z);
  return length - length / scale;
}

implicit::Shape<double> double_shape(const Vec& x) {
  implicit::Shape<double> s{x[0], x[1], x[2], x[kE1], x[kE2], x[kKx], x[kKy], x[kK], x[kAlpha]};
  s.taper = x[kKx] != 0.0 || x[kKy] != 0.0;
  s.bend = x[kK] != 0.0;
  return s;
}

void residuals_of(const Eigen::Matrix3Xd& points, const State& st, SuperquadricCost cost,
                  Eigen::VectorXd& r) {
  const Eigen::Matrix3d rt = st.rotation.transpose();
  const Eigen::Vector3d t(st.x[kT], st.x[kT + 1], st.x[kT + 2]);
  const implicit::Shape<double> s = double_shape(st.x);
  r.resize(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d q = rt * (points.col(i) - t);
    r(i) = point_residual(q.x(), q.y(), q.z(), s, cost);
  }
}

// Jacobian (n x m, m = number of free parameters) and residuals at st (w = 0). The jets carry
// only the free shape parameters (slots 0..ms-1) and the point's local coordinates (slots
// ms..ms+2); the six pose partials follow by the chain rule, since local = q + [q]x w with
// q = R^T (p - t): dr/dw = g x q and dr/dt = -R g for g = dr/dlocal. Rigid fits thus run on
// 8-wide jets instead of 14 (most of the cost of a fit is here).
template <int N>
void jacobian_of(const Eigen::Matrix3Xd& points, const State& st, const std::array<int, kParams>& slot,
                 bool taper, bool bend, SuperquadricCost cost, Eigen::MatrixXd& jac, Eigen::VectorXd& r) {
  using J = Jet<N>;
  int ms = 0;  // free shape parameters (they come first in the slot order)
  for (int j = 0; j < kW; ++j) ms += slot[j] >= 0;
  const bool pose = slot[kW] >= 0;
  std::array<J, kW> v;
  for (int j = 0; j < kW; ++j) v[j] = slot[j] >= 0 ? J(st.x[j], slot[j]) : J(st.x[j]);
  implicit::Shape<J> s{v[0], v[1], v[2], v[kE1], v[kE2], v[kKx], v[kKy], v[kK], v[kAlpha]};
  s.taper = taper;
  s.bend = bend;
  const Eigen::Matrix3d rt = st.rotation.transpose();
  const Eigen::Vector3d t(st.x[kT], st.x[kT + 1], st.x[kT + 2]);
  const int m = ms + (pose ? 6 : 0);
  jac.resize(points.cols(), m);
  r.resize(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d q = rt * (points.col(i) - t);
    J x(q.x()), y(q.y()), z(q.z());
    if (pose) {
      x.v(ms) = 1.0;
      y.v(ms + 1) = 1.0;
      z.v(ms + 2) = 1.0;
    }
    const J res = point_residual(x, y, z, s, cost);
    r(i) = res.a;
    for (int j = 0; j < ms; ++j) jac(i, j) = res.v(j);
    if (pose) {
      const Eigen::Vector3d g(res.v(ms), res.v(ms + 1), res.v(ms + 2));
      const Eigen::Vector3d dw = g.cross(q);
      const Eigen::Vector3d dt = -(st.rotation * g);
      for (int a = 0; a < 3; ++a) {
        jac(i, ms + a) = dw(a);
        jac(i, ms + 3 + a) = dt(a);
      }
    }
  }
}

double rho(double r, double c, RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone: return 0.5 * r * r;
    case RobustLoss::kHuber: {
      const double a = std::abs(r);
      return a <= c ? 0.5 * r * r : c * (a - 0.5 * c);
    }
    case RobustLoss::kCauchy: return 0.5 * c * c * std::log1p((r / c) * (r / c));
  }
  return 0.5 * r * r;
}

double weight(double r, double c, RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone: return 1.0;
    case RobustLoss::kHuber: return std::abs(r) <= c ? 1.0 : c / std::abs(r);
    case RobustLoss::kCauchy: return 1.0 / (1.0 + (r / c) * (r / c));
  }
  return 1.0;
}

double total_cost(const Eigen::VectorXd& r, double c, RobustLoss loss) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) sum += rho(r(i), c, loss);
  return sum;
}

double robust_scale(const Eigen::VectorXd& r, const SuperquadricLeastSquaresOptions& o) {
  if (o.loss == RobustLoss::kNone) return 0.0;
  std::vector<double> a(static_cast<size_t>(r.size()));
  for (Eigen::Index i = 0; i < r.size(); ++i) a[static_cast<size_t>(i)] = std::abs(r(i));
  const auto mid = a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2);
  std::nth_element(a.begin(), mid, a.end());
  return std::max({o.robust_scale_factor * 1.4826 * *mid, o.min_robust_scale, 1e-12});
}

// Projects a trial point onto the bounds.
void project(Vec& x, const SuperquadricLeastSquaresOptions& o) {
  for (int a = 0; a < 3; ++a) x[kA1 + a] = std::max(x[kA1 + a], o.min_size);
  x[kE1] = std::clamp(x[kE1], 0.1, 1.9);
  x[kE2] = std::clamp(x[kE2], 0.1, 1.9);
  x[kKx] = std::clamp(x[kKx], -1.0, 1.0);
  x[kKy] = std::clamp(x[kKy], -1.0, 1.0);
  const double k_max = std::min(o.max_bend_angle / x[2], o.max_bend_extent / std::max(x[0], x[1]));
  x[kK] = std::clamp(x[kK], -k_max, k_max);
}

State fold_rotation(const State& s) {
  State out = s;
  const Eigen::Vector3d w(s.x[kW], s.x[kW + 1], s.x[kW + 2]);
  const double angle = w.norm();
  if (angle > 0.0) out.rotation = s.rotation * Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  // Re-orthonormalise against drift.
  const Eigen::Quaterniond q(out.rotation);
  out.rotation = q.normalized().toRotationMatrix();
  out.x[kW] = out.x[kW + 1] = out.x[kW + 2] = 0.0;
  return out;
}

void normalise(SuperquadricParameters& p) {
  if (p.k < 0.0) {
    p.k = -p.k;
    p.alpha += M_PI;
  }
  if (p.k == 0.0) p.alpha = 0.0;
  p.alpha = std::remainder(p.alpha, 2.0 * M_PI);
}

}  // namespace

Eigen::VectorXd superquadric_residuals(const Eigen::Matrix3Xd& points, const SuperquadricParameters& p,
                                       SuperquadricCost cost) {
  Eigen::VectorXd r;
  residuals_of(points, to_state(p), cost, r);
  return r;
}

SuperquadricLeastSquaresResult refine_superquadric(const Eigen::Matrix3Xd& points,
                                                   const SuperquadricParameters& start,
                                                   const SuperquadricLeastSquaresOptions& o) {
  if (points.cols() == 0) throw std::invalid_argument("refine_superquadric: no points");
  std::array<int, kParams> slot;
  slot.fill(-1);
  int m = 0;
  auto free = [&](int first, int count, bool on) {
    for (int j = first; j < first + count; ++j) slot[j] = on ? m++ : -1;
  };
  free(kA1, 3, o.free_size);
  free(kE1, 2, o.free_exponents);
  free(kKx, 2, o.free_taper);
  free(kK, 2, o.free_bend);
  free(kW, 3, o.free_pose);
  free(kT, 3, o.free_pose);
  const int jet_width = (m - (o.free_pose ? 6 : 0)) + 3;

  State st = to_state(start);
  project(st.x, o);
  SuperquadricLeastSquaresResult result;
  Eigen::MatrixXd jac;
  Eigen::VectorXd r, r_trial, wts;
  double lambda = 1e-3;
  const bool taper = o.free_taper || st.x[kKx] != 0.0 || st.x[kKy] != 0.0;
  const bool bend = o.free_bend || st.x[kK] != 0.0;
  auto jacobian = [&]() {
    // Jet width: free shape parameters + 3 local coordinates, rounded up to an even size
    // (Eigen vectorises fixed-size jets only in whole SIMD packets).
    if (jet_width <= 8) jacobian_of<8>(points, st, slot, taper, bend, o.cost, jac, r);
    else if (jet_width <= 10) jacobian_of<10>(points, st, slot, taper, bend, o.cost, jac, r);
    else jacobian_of<12>(points, st, slot, taper, bend, o.cost, jac, r);
  };
  double c = 0.0;
  double cost = 0.0;
  if (m == 0) {
    residuals_of(points, st, o.cost, r);
    c = robust_scale(r, o);
    result.parameters = to_parameters(st);
    normalise(result.parameters);
    result.cost = total_cost(r, c, o.loss);
    result.robust_scale = c;
    result.converged = true;
    return result;
  }
  jacobian();
  for (int iter = 0; iter < o.max_iterations; ++iter) {
    result.iterations = iter + 1;
    c = robust_scale(r, o);
    cost = total_cost(r, c, o.loss);
    if (!(cost > 1e-28)) {
      result.converged = true;
      break;
    }
    wts.resize(r.size());
    for (Eigen::Index i = 0; i < r.size(); ++i) wts(i) = weight(r(i), c, o.loss);
    const Eigen::MatrixXd a = jac.transpose() * wts.asDiagonal() * jac;
    const Eigen::VectorXd g = jac.transpose() * (wts.cwiseProduct(r));
    Eigen::VectorXd d = a.diagonal();
    const double dmax = std::max(d.maxCoeff(), 1e-300);
    d = d.cwiseMax(1e-9 * dmax);
    bool accepted = false;
    double trial_cost = cost;
    State trial;
    while (lambda < 1e12) {
      Eigen::MatrixXd damped = a;
      damped.diagonal() += lambda * d;
      const Eigen::VectorXd step = damped.ldlt().solve(-g);
      if (!step.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      trial = st;
      for (int j = 0; j < kParams; ++j) {
        if (slot[j] >= 0) trial.x[j] += step(slot[j]);
      }
      project(trial.x, o);
      trial = fold_rotation(trial);
      residuals_of(points, trial, o.cost, r_trial);
      trial_cost = total_cost(r_trial, c, o.loss);
      if (std::isfinite(trial_cost) && trial_cost < cost) {
        accepted = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!accepted) {
      result.converged = true;  // no descent direction left: a (local) minimum
      break;
    }
    lambda = std::max(lambda / 10.0, 1e-9);
    const double gain = (cost - trial_cost) / cost;
    st = trial;
    if (gain < o.relative_tolerance) {
      residuals_of(points, st, o.cost, r);
      result.converged = true;
      break;
    }
    jacobian();
  }
  c = robust_scale(r, o);
  result.parameters = to_parameters(st);
  normalise(result.parameters);
  result.cost = total_cost(r, c, o.loss);
  result.robust_scale = c;
  return result;
}

}  // namespace gbc
