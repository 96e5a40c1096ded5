#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gbc {

/// The parameters of a superquadric with tapering and bending (thesis 3.5.2, appendix A), as
/// plain named fields; `Superquadric` validates them.
///
/// Local frame: the undeformed superquadric is centred at the origin with its axes along x, y,
/// z; tapering (A.3-A.7) and bending (A.8-A.10) act along local z; `rotation`/`translation`
/// then place it in the world: p_world = rotation * p_local + translation.
struct SuperquadricParameters {
  Eigen::Vector3d size{1.0, 1.0, 1.0};  ///< a1, a2, a3: semi-axes along local x, y, z, m (> 0)
  double e1 = 1.0;    ///< exponent of the z profile ("north-south"), [0.1, 1.9]; 0.1 square, 1 round
  double e2 = 1.0;    ///< exponent of the xy cross-section ("east-west"), [0.1, 1.9]
  double kx = 0.0;    ///< tapering of x along z, [-1, 1] (A.4-A.5); > 0 widens towards +z
  double ky = 0.0;    ///< tapering of y along z, [-1, 1]
  double k = 0.0;     ///< bending curvature, 1/m (>= 0; 0 is straight); the z axis becomes an arc of radius 1/k
  double alpha = 0.0; ///< bending-plane angle about local z from local x, rad; the part bends towards it
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< local -> world rotation (proper, orthonormal)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< local origin in the world, m
};

/// A superquadric solid with tapering and bending: the value type the fitter estimates and the
/// shape generator assembles.
///
/// Invariants: sizes finite and > 0; e1, e2 in [0.1, 1.9]; |kx|, |ky| <= 1; k finite and >= 0;
/// alpha finite; rotation orthonormal with determinant +1 (to 1e-6); translation finite.
/// Bending is one-to-one only while k * a1-ish extents stay below 1 and k * a3 < pi (the part
/// does not wrap past its bending centre); that is the caller's modelling choice, not checked.
class Superquadric {
 public:
  /// The unit sphere at the origin.
  Superquadric();

  /// @throws std::invalid_argument if a parameter breaks the invariants above; the message
  ///         names every offending field and its value.
  explicit Superquadric(const SuperquadricParameters& parameters);

  const SuperquadricParameters& parameters() const { return p_; }
  const Eigen::Vector3d& size() const { return p_.size; }
  double e1() const { return p_.e1; }
  double e2() const { return p_.e2; }
  double kx() const { return p_.kx; }
  double ky() const { return p_.ky; }
  double k() const { return p_.k; }
  double alpha() const { return p_.alpha; }
  const Eigen::Matrix3d& rotation() const { return p_.rotation; }
  const Eigen::Vector3d& translation() const { return p_.translation; }
  /// local -> world rigid transform.
  Eigen::Isometry3d pose() const;

  /// The inside-outside function F = f^e1 of Solina & Bajcsy (thesis eq. 3.6 with A.7/A.10):
  /// < 1 inside, 1 on the surface, > 1 outside.
  /// @param p_world point, world frame, m.
  double inside_outside(const Eigen::Vector3d& p_world) const;

  /// sqrt(F) = f^(e1/2) at a world point. It is homogeneous of degree 1 in the canonical
  /// (undeformed, local) coordinates c: c / radial_scale lies on the surface along the ray from
  /// the centre, which makes |c| (1 - 1/radial_scale) a distance-like measure.
  /// @param p_world point, world frame, m.
  double radial_scale(const Eigen::Vector3d& p_world) const;

  /// f^(e1/2) for a point already in canonical coordinates (inverse pose, bending and tapering
  /// applied). Computed after dividing by the largest |c_i / a_i| so that no power overflows
  /// even for e = 0.1 (exponents up to 20 on the squares).
  /// @param c canonical point, m.
  double canonical_radial_scale(const Eigen::Vector3d& c) const;

  /// World -> canonical: inverse pose, inverse bending (A.9), inverse tapering (A.6).
  /// @param p_world point, world frame, m. @return canonical point, m.
  Eigen::Vector3d world_to_canonical(const Eigen::Vector3d& p_world) const;

  /// Canonical -> world: tapering (A.3), then bending (A.8), then pose (the forward model).
  /// @param c canonical point, m. @return world point, m.
  Eigen::Vector3d canonical_to_world(const Eigen::Vector3d& c) const;

  /// Gradient of inside_outside (F) at a world point, world frame, 1/m: exact derivative of the
  /// full chain (inverse pose, bending A.9, tapering A.6, A.1) by forward-mode differentiation.
  /// Points at the centre (where F is not differentiable for e < 1) give the zero vector.
  /// @param p_world point, world frame, m.
  Eigen::Vector3d inside_outside_gradient(const Eigen::Vector3d& p_world) const;

  /// Signed radial (Euclidean-like) distance to the surface, m: the length |p - s| to the surface
  /// point s where the ray from the centre through p crosses the surface, traced in canonical
  /// coordinates (c / radial_scale) and mapped forward, so it is a true world length along a
  /// curve-following ray; > 0 outside, < 0 inside, 0 on the surface. It is >= the Euclidean
  /// distance and equal to it on spheres. The centre itself gives -min(a1, a2, a3).
  /// @param p_world point, world frame, m.
  double radial_distance(const Eigen::Vector3d& p_world) const;

  /// Volume, m^3: 2 a1 a2 a3 e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2) (Jaklic, Leonardis & Solina
  /// 2000, eq. 2.60) times the tapering factor 1 + kx ky m2(e1), where
  /// m2 = B(3 e1/2, e1 + 1) / B(e1/2, e1 + 1) is the cross-section-weighted mean of (z/a3)^2
  /// (1/5 for ellipsoids, -> 1/3 for cylinders); the first-order tapering term integrates to
  /// zero. Bending (inside its one-to-one range) preserves volume: its Jacobian 1 - k r has
  /// zero mean over the symmetric cross-sections.
  double volume() const;

  /// The bending angle gamma, rad: the angle k z of A.9 at the end of the part, z = a3, i.e.
  /// the angle by which the axis has turned between the centre and either end (the two end
  /// faces make 2 gamma). 0 for straight parts.
  double bend_angle() const { return p_.k * p_.size.z(); }

  /// Point of the undeformed superquadric at latitude eta in [-pi/2, pi/2] and longitude omega
  /// (rad, any value, 2 pi periodic): (a1 C(eta)^e1 C(omega)^e2, a2 C(eta)^e1 S(omega)^e2,
  /// a3 S(eta)^e1) with signed powers. Local frame, m.
  Eigen::Vector3d canonical_surface_point(double eta, double omega) const;

  /// The same surface point after tapering, bending and pose: world frame, m.
  Eigen::Vector3d surface_point(double eta, double omega) const;

 private:
  SuperquadricParameters p_;
};

}  // namespace gbc
