#pragma once

#include <Eigen/Core>

namespace gbc {

// The two global deformations of a superquadric along its local z axis (thesis appendix A,
// after Solina & Bajcsy 1990). Points are in the superquadric's local frame, metres. The
// forward maps take a point of the undeformed ("canonical") superquadric to the deformed one;
// the model applies tapering first, then bending, and the inside-outside function undoes them
// in the reverse order.

/// Linear tapering along z (eqs. A.3-A.4): X = (kx z / a3 + 1) x, Y = (ky z / a3 + 1) y, Z = z.
///
/// @param p   canonical point (x, y, z), m.
/// @param kx  tapering along x, in [-1, 1] (A.5); ky likewise along y.
/// @param a3  superquadric size along z, m (> 0).
Eigen::Vector3d apply_tapering(const Eigen::Vector3d& p, double kx, double ky, double a3);

/// Inverse tapering (eq. A.6): x = X / (kx Z / a3 + 1), y = Y / (ky Z / a3 + 1), z = Z.
///
/// Where a tapering factor is <= 0 (only for |Z| >= a3 with |k| = 1, beyond the apex of a fully
/// tapered part) the factor is replaced by a tiny positive number: such points are outside
/// the superquadric anyway (|z| >= a3), and they stay outside instead of producing Inf/NaN.
/// Arguments as apply_tapering; `p` is the tapered point (X, Y, Z), m.
Eigen::Vector3d invert_tapering(const Eigen::Vector3d& p, double kx, double ky, double a3);

/// Circular bending along z in the plane through z at angle alpha from x (eq. A.8): the
/// component r = x cos(alpha) + y sin(alpha) of a point in the bending plane is bent about
/// a centre at distance 1/k, so the z axis becomes an arc of radius 1/k turned by gamma = k z.
///
/// @param p      tapered point (x, y, z), m.
/// @param k      curvature, 1/m (>= 0; 0 is no bending).
/// @param alpha  bending-plane angle about z, rad.
/// The map is one-to-one where k r < 1 and |k z| < pi (the part does not wrap past its bending
/// centre or around a full turn); synthetic parts are built inside that range.
Eigen::Vector3d apply_bending(const Eigen::Vector3d& p, double k, double alpha);

/// Inverse bending (eq. A.9): R = X cos(alpha) + Y sin(alpha), gamma = atan2(Z, 1/k - R),
/// r = 1/k - sqrt(Z^2 + (1/k - R)^2), z = gamma / k, then x, y moved back by (R - r) along the
/// bending direction. Written in forms that stay accurate as k -> 0 (no 1/k - R cancellation).
/// Arguments as apply_bending; `p` is the bent point (X, Y, Z), m.
Eigen::Vector3d invert_bending(const Eigen::Vector3d& p, double k, double alpha);

}  // namespace gbc
