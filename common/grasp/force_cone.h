#pragma once

#include <Eigen/Core>
#include <vector>

namespace gbc {

/// The cone spanned by contact force directions in R^3, for a necessary condition of the new
/// force-closure test that costs a few dozen flops per candidate. Prop. 21 accepts an nth finger
/// when -gamma = B lambda with lambda > 0 for a basis B of the first fingers' primitive wrenches;
/// the force rows of that equation say that the force part of -gamma lies in the cone of the
/// first fingers' force directions. When it lies outside, no basis can prove the grasp, so the
/// 6-D set-up and test are not needed (bench_fc on the 762-vertex sphere: it decides 50 % of the
/// 4th fingers against first fingers that are not force closure, 56 % of those the test rejects).
///
/// How. The cone is tested only when it lies in the open half-space s . f > 0 of an axis s
/// (given, or the generators' mean direction); it is then pointed, and a point x with
/// s . x > 0 is in it exactly when its central projection x / (s . x) onto the plane s . f = 1
/// lies in the convex hull of the generators' projections, i.e. when the vectors from it to
/// them do not all lie in one open half-plane (one pass keeping their angular extent, which
/// stays below pi while they do). Any doubt (a generator within the margin of that plane, a
/// projection on a hull edge, an extent within the margin of pi) answers "not excluded": the
/// screen may let through points that are outside, never reject points that are inside.
class ForceCone {
 public:
  /// An empty cone that excludes nothing (reset gives it generators).
  ForceCone() = default;

  /// @param forces 3 x k force directions, any positive lengths (the top rows of primitive
  ///               wrenches: unit contact forces, k = (n-1) m).
  /// @param axis   a direction expected inside the cone, any length: the generators must all lie
  ///               on its positive side for the cone to exclude anything, so the best one has the
  ///               largest smallest angle to them (for friction cones: smallest_cap_axis of the
  ///               cones' axes, the inward normals); zero: the generators' mean direction.
  /// @throws std::invalid_argument if k = 0 or a column is zero or not finite (column named), or
  ///         the axis is not finite.
  explicit ForceCone(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& forces,
                     const Eigen::Vector3d& axis = Eigen::Vector3d::Zero());

  /// Re-targets the cone, reusing its buffers (no allocation once sized). Same contract as the
  /// constructor.
  void reset(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& forces,
             const Eigen::Vector3d& axis = Eigen::Vector3d::Zero());

  /// True when the generators lie strictly inside an open half-space (with a relative margin of
  /// 1e-9): the cone is pointed, so they do not positively span R^3 and no strictly positive
  /// combination of them is zero. Only then can excludes() answer true.
  bool pointed() const { return pointed_; }

  /// True only when x is certainly outside the cone: no combination of the generators with
  /// non-negative coefficients equals it (x zero or not finite: false).
  /// @param x a 3-vector, any length.
  bool excludes(const Eigen::Vector3d& x) const;

 private:
  bool pointed_ = false;
  Eigen::Vector3d axis_ = Eigen::Vector3d::Zero();  // unit s
  Eigen::Vector3d u_ = Eigen::Vector3d::Zero();     // plane frame: u, v independent (not unit), both orthogonal to s
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  std::vector<double> projected_;  // 2 k coordinates of the generators' projections (u, v)
  double scale_ = 0.0;             // largest |projection|: the size of the hull in the plane
};

/// Centre of the smallest spherical cap holding unit directions (the axis of ForceCone for
/// friction cones: cones of one half-angle around these axes all lie on the positive side of it
/// when any direction does). Exact for up to 8 directions by trying the cap of every pair and the
/// circumscribed cap of every triple; zero when no cap smaller than a hemisphere holds them (then
/// no direction has them all on its positive side, with a 1e-9 margin).
/// @param directions 3 x p unit vectors, p >= 1 (p > 8: the normalised mean, not the smallest cap).
/// @return a unit vector, or zero.
Eigen::Vector3d smallest_cap_axis(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& directions);

}  // namespace gbc
