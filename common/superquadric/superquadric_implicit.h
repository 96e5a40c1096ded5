#pragma once

#include <algorithm>
#include <cmath>

#include "superquadric/jet.h"

namespace gbc::implicit {

// The inside-outside function of a tapered and bent superquadric (thesis A.1, A.6, A.9, A.10)
// written once as templates over the scalar type, so that the same formulas give values
// (double) and exact derivatives (Jet<N>) for the gradient of F and the fitters' Jacobians.
// Local frame, metres. Unlike superquadric_deformation.h, the bending curvature k may be
// negative here (k < 0 bends towards alpha + pi): the fitters let k pass smoothly through 0.

/// Shape parameters on scalar type T. `taper` / `bend` say whether the deformation is
/// evaluated at all (false: skipped, as if kx = ky = 0 / k = 0, which saves work).
template <class T>
struct Shape {
  T a1, a2, a3, e1, e2, kx, ky, k, alpha;
  bool taper = false;
  bool bend = false;
};

/// x^y for x >= 0 (0 for x ~ 0, where every use here has y >= 1/1.9 > 0 and a vanishing
/// derivative); on jets both x and y may carry derivatives.
/// On doubles exp(y log x): about twice as fast as std::pow, relative error ~ |y log x| ulp.
inline double power(double x, double y) { return x <= 1e-300 ? 0.0 : std::exp(y * std::log(x)); }
template <class T>
T power(const T& x, const T& y) {
  if (value_of(x) <= 1e-300) return T(0.0);
  return pow(x, y);
}

/// atan(u) / u, smooth through u = 0.
template <class T>
T atan_over(const T& u) {
  using std::atan;
  if (std::abs(value_of(u)) < 1e-4) return 1.0 - u * u / 3.0;
  return atan(u) / u;
}

/// Inverse bending (A.9) of the local point (X, Y, Z), in place; accurate as k -> 0 and valid
/// for either sign of k.
template <class T>
void invert_bending(T& X, T& Y, T& Z, const T& k, const T& alpha) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T ca = cos(alpha);
  const T sa = sin(alpha);
  const T big_r = X * ca + Y * sa;
  const T w = 1.0 - k * big_r;  // k times the distance of the point's plane from the centre
  const T kz = k * Z;
  const T q = sqrt(kz * kz + w * w);
  // r = (1 - q) / k = (2R - k (R^2 + Z^2)) / (1 + q): no cancellation for small k.
  const T r = (2.0 * big_r - k * (big_r * big_r + Z * Z)) / (1.0 + q);
  T z;
  if (value_of(w) > 1e-9) {
    z = (Z / w) * atan_over(kz / w);  // gamma / k with gamma = atan(kZ / (1 - kR))
  } else {
    z = atan2(kz, w) / k;  // beyond the bending centre: k is far from 0 here
  }
  const T shift = big_r - r;
  X = X - ca * shift;
  Y = Y - sa * shift;
  Z = z;
}

/// Inverse tapering (A.6), in place; factors clamped to a tiny positive number as in
/// invert_tapering (points beyond a full taper's apex stay outside).
template <class T>
void invert_tapering(T& X, T& Y, const T& Z, const T& kx, const T& ky, const T& a3) {
  T fx = kx * Z / a3 + 1.0;
  T fy = ky * Z / a3 + 1.0;
  if (value_of(fx) < 1e-12) fx = T(1e-12);
  if (value_of(fy) < 1e-12) fy = T(1e-12);
  X = X / fx;
  Y = Y / fy;
}

/// f^(e1/2) of a canonical point (A.1), homogeneous of degree 1: computed after dividing by the
/// largest |c_i / a_i| so that no power overflows, with powers taken on squares.
template <class T>
T canonical_radial_scale(const T& x, const T& y, const T& z, const Shape<T>& s) {
  T u = x / s.a1;
  T v = y / s.a2;
  T w = z / s.a3;
  u = u * u;
  v = v * v;
  w = w * w;
  const double m = std::max({value_of(u), value_of(v), value_of(w)});
  if (m <= 0.0) return T(0.0);
  const int which = value_of(u) == m ? 0 : (value_of(v) == m ? 1 : 2);
  const T scale2 = which == 0 ? u : (which == 1 ? v : w);  // (max |c_i / a_i|)^2
  // The largest ratio is exactly 1 after the division (with zero derivative), and so is its
  // power: skipping it saves one of the five powers, the cost of this function.
  const T inv_e2 = 1.0 / s.e2;
  const T pu = which == 0 ? T(1.0) : power(u / scale2, inv_e2);
  const T pv = which == 1 ? T(1.0) : power(v / scale2, inv_e2);
  const T cross = pu + pv;
  const T pw = which == 2 ? T(1.0) : power(w / scale2, 1.0 / s.e1);
  const T f = power(cross, s.e2 / s.e1) + pw;
  using std::sqrt;
  return sqrt(scale2) * power(f, 0.5 * s.e1);
}

/// Local point -> canonical point: inverse bending, then inverse tapering (in place).
template <class T>
void local_to_canonical(T& x, T& y, T& z, const Shape<T>& s) {
  if (s.bend) invert_bending(x, y, z, s.k, s.alpha);
  if (s.taper) invert_tapering(x, y, z, s.kx, s.ky, s.a3);
}

}  // namespace gbc::implicit
