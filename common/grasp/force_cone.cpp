#include "grasp/force_cone.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gbc {

namespace {

// Relative margin of every decision that lets excludes() answer true.
constexpr double kMargin = 1e-9;

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

ForceCone::ForceCone(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& forces,
                     const Eigen::Vector3d& axis) {
  reset(forces, axis);
}

void ForceCone::reset(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& forces,
                      const Eigen::Vector3d& axis) {
  const Eigen::Index k = forces.cols();
  if (k == 0) throw std::invalid_argument("ForceCone: no force directions");
  if (!axis.allFinite()) throw std::invalid_argument("ForceCone: the axis is not finite");
  pointed_ = false;
  for (Eigen::Index i = 0; i < k; ++i) {
    const double squared = forces.col(i).squaredNorm();
    if (!(squared > 0.0 && std::isfinite(squared))) {
      throw std::invalid_argument("ForceCone: force direction " + std::to_string(i) +
                                  " is zero or not finite (length " + std::to_string(std::sqrt(squared)) + ")");
    }
  }
  const double axis_length = axis.norm();
  if (axis_length > 0.0) {
    axis_ = axis / axis_length;
  } else {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < k; ++i) sum += forces.col(i).normalized();
    const double sum_length = sum.norm();
    // Generators that (nearly) cancel: no half-space to project from (they may span R^3).
    if (!(sum_length > kMargin * static_cast<double>(k))) return;
    axis_ = sum / sum_length;
  }
  // Any two independent directions in the plane will do: whether a point lies in the hull of
  // others does not change under a linear map of the plane (no normalisation needed).
  Eigen::Index least = 0;
  axis_.cwiseAbs().minCoeff(&least);
  u_ = axis_.cross(Eigen::Vector3d::Unit(least));
  v_ = axis_.cross(u_);
  projected_.resize(static_cast<std::size_t>(2 * k));
  scale_ = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    const double along = axis_.dot(forces.col(i));
    // Not in the open half-space (with the margin): undecided.
    if (!(along > 0.0 && along * along > kMargin * kMargin * forces.col(i).squaredNorm())) return;
    const double pu = u_.dot(forces.col(i)) / along, pv = v_.dot(forces.col(i)) / along;
    projected_[static_cast<std::size_t>(2 * i)] = pu;
    projected_[static_cast<std::size_t>(2 * i + 1)] = pv;
    scale_ = std::max(scale_, std::max(std::abs(pu), std::abs(pv)));
  }
  pointed_ = true;
}

bool ForceCone::excludes(const Eigen::Vector3d& x) const {
  if (!pointed_) return false;
  const double length = x.norm();
  if (!(length > 0.0 && std::isfinite(length))) return false;
  const double along = axis_.dot(x);
  // The cone lies in s . f > 0 (every generator does): x on the far side of that plane is out.
  if (along <= -kMargin * length) return true;
  if (along <= kMargin * length) return false;  // (nearly) in the plane: undecided
  const double xu = u_.dot(x) / along, xv = v_.dot(x) / along;
  const double tiny = kMargin * std::max({1.0, scale_, std::abs(xu), std::abs(xv)});
  // The vectors q_i from x's projection to the generators' lie in an open half-plane exactly when
  // the projection is outside their hull. Keep their angular extent [lo, hi] (below pi).
  const std::size_t count = projected_.size() / 2;
  double lo_u = projected_[0] - xu, lo_v = projected_[1] - xv;
  if (std::abs(lo_u) <= tiny && std::abs(lo_v) <= tiny) return false;  // x on a generator's ray
  double hi_u = lo_u, hi_v = lo_v;
  for (std::size_t i = 1; i < count; ++i) {
    const double qu = projected_[2 * i] - xu, qv = projected_[2 * i + 1] - xv;
    if (std::abs(qu) <= tiny && std::abs(qv) <= tiny) return false;
    const double from_lo = cross2(lo_u, lo_v, qu, qv), to_hi = cross2(qu, qv, hi_u, hi_v);
    if (from_lo >= 0.0 && to_hi >= 0.0) {
      // Inside [lo, hi] - unless lo = hi and q points the opposite way (an extent of pi).
      if (lo_u * qu + lo_v * qv < 0.0 && hi_u * qu + hi_v * qv < 0.0) return false;
    } else if (from_lo < 0.0 && to_hi > 0.0) {
      lo_u = qu;  // clockwise of lo, and [q, hi] still below pi
      lo_v = qv;
    } else if (to_hi < 0.0 && from_lo > 0.0) {
      hi_u = qu;  // counter-clockwise of hi, and [lo, q] still below pi
      hi_v = qv;
    } else {
      return false;  // the extent would reach pi: the projection is inside (or on) the hull
    }
  }
  // An extent within the margin of pi leaves the projection (nearly) on the hull: undecided.
  const double lo_length = std::hypot(lo_u, lo_v), hi_length = std::hypot(hi_u, hi_v);
  if (lo_u * hi_u + lo_v * hi_v < 0.0 && cross2(lo_u, lo_v, hi_u, hi_v) < kMargin * lo_length * hi_length) return false;
  return true;
}

Eigen::Vector3d smallest_cap_axis(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& directions) {
  const Eigen::Index p = directions.cols();
  if (p == 0) return Eigen::Vector3d::Zero();
  if (p == 1) return directions.col(0).normalized();
  if (p > 8) {
    const Eigen::Vector3d mean = directions.rowwise().sum();
    const double length = mean.norm();
    return length > kMargin ? Eigen::Vector3d(mean / length) : Eigen::Vector3d::Zero();
  }
  if (p == 3) {
    // Three fingers (the 4-finger grasp), once per draw, without trying every candidate: the
    // smallest cap is the one on the farthest pair (a, b) when it holds the third direction c,
    // else the circumscribed one.
    Eigen::Vector3d a = directions.col(0), b = directions.col(1), c = directions.col(2);
    const double ab = a.dot(b), ac = a.dot(c), bc = b.dot(c);
    if (ac < ab && ac <= bc) std::swap(b, c);       // (a, c) farthest
    else if (bc < ab && bc < ac) std::swap(a, c);  // (b, c) farthest
    const double cosine_ab = a.dot(b);
    const Eigen::Vector3d middle = a + b;
    Eigen::Vector3d centre;
    if (middle.dot(c) >= 1.0 + cosine_ab) {
      centre = middle;
    } else {
      centre = (b - a).cross(c - a);
      if (centre.dot(a) < 0.0) centre = -centre;
    }
    const double length = centre.norm();
    if (!(length > 0.0)) return Eigen::Vector3d::Zero();
    centre /= length;
    const double cosine = std::min({centre.dot(a), centre.dot(b), centre.dot(c)});
    return cosine > kMargin ? centre : Eigen::Vector3d::Zero();
  }
  // A cap is given by its centre c and its smallest cosine: it holds d when c . d >= that.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cosine = kMargin;  // smaller than a hemisphere, with the margin
  auto consider = [&](const Eigen::Vector3d& centre) {
    double cosine = 1.0;
    for (Eigen::Index i = 0; i < p && cosine > best_cosine; ++i) cosine = std::min(cosine, centre.dot(directions.col(i)));
    if (cosine > best_cosine) {
      best_cosine = cosine;
      best = centre;
    }
  };
  for (Eigen::Index i = 0; i < p; ++i) {
    for (Eigen::Index j = i + 1; j < p; ++j) {
      const Eigen::Vector3d middle = directions.col(i) + directions.col(j);
      const double length = middle.norm();
      if (length > kMargin) consider(middle / length);
      for (Eigen::Index l = j + 1; l < p; ++l) {
        // The circumscribed cap's centre is normal to the plane through the three points.
        Eigen::Vector3d normal = (directions.col(j) - directions.col(i)).cross(directions.col(l) - directions.col(i));
        const double normal_length = normal.norm();
        if (!(normal_length > kMargin)) continue;
        normal /= normal_length;
        consider(normal.dot(directions.col(i)) >= 0.0 ? normal : Eigen::Vector3d(-normal));
      }
    }
  }
  return best;
}

}  // namespace gbc
