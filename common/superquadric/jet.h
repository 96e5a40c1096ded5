#pragma once

#include <cmath>

#include <Eigen/Core>

// The jet operators must inline into the residual loops: as calls they cost more than the math.
#if defined(__GNUC__)
#define GBC_JET_INLINE inline __attribute__((always_inline))
#else
#define GBC_JET_INLINE inline
#endif

namespace gbc {

/// A forward-mode dual number with N fixed-size partial derivatives (Ceres-style "jet"): the
/// fitter evaluates its residuals on Jet<N> to get exact Jacobians without hand derivation.
/// Only the operations the superquadric residuals need are provided. A fixed N keeps the
/// derivatives on the stack (Eigen's AutoDiffScalar with a dynamic vector allocates per op).
template <int N>
struct Jet {
  double a = 0.0;                                       ///< value
  Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Zero();  ///< partials

  Jet() = default;
  // Implicit on purpose: constants mix freely with jets in the templated formulas.
  Jet(double value) : a(value) {}  // NOLINT(google-explicit-constructor)
  /// The independent variable number `slot` (0 <= slot < N) with the given value.
  Jet(double value, int slot) : a(value) { v(slot) = 1.0; }
};

template <int N> GBC_JET_INLINE Jet<N> operator+(const Jet<N>& x, const Jet<N>& y) { Jet<N> r; r.a = x.a + y.a; r.v = x.v + y.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator-(const Jet<N>& x, const Jet<N>& y) { Jet<N> r; r.a = x.a - y.a; r.v = x.v - y.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator-(const Jet<N>& x) { Jet<N> r; r.a = -x.a; r.v = -x.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator*(const Jet<N>& x, const Jet<N>& y) { Jet<N> r; r.a = x.a * y.a; r.v = y.a * x.v + x.a * y.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator/(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> r; const double inv = 1.0 / y.a; r.a = x.a * inv; r.v = (x.v - r.a * y.v) * inv; return r;
}
template <int N> GBC_JET_INLINE Jet<N> operator+(const Jet<N>& x, double s) { Jet<N> r = x; r.a += s; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator+(double s, const Jet<N>& x) { return x + s; }
template <int N> GBC_JET_INLINE Jet<N> operator-(const Jet<N>& x, double s) { Jet<N> r = x; r.a -= s; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator-(double s, const Jet<N>& x) { Jet<N> r; r.a = s - x.a; r.v = -x.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator*(const Jet<N>& x, double s) { Jet<N> r; r.a = x.a * s; r.v = x.v * s; return r; }
template <int N> GBC_JET_INLINE Jet<N> operator*(double s, const Jet<N>& x) { return x * s; }
template <int N> GBC_JET_INLINE Jet<N> operator/(const Jet<N>& x, double s) { return x * (1.0 / s); }
template <int N> GBC_JET_INLINE Jet<N> operator/(double s, const Jet<N>& x) {
  Jet<N> r; r.a = s / x.a; r.v = (-r.a / x.a) * x.v; return r;
}

// Partials are scaled by a reciprocal: a vector divided by a scalar divides every lane.
template <int N> GBC_JET_INLINE Jet<N> sqrt(const Jet<N>& x) { Jet<N> r; r.a = std::sqrt(x.a); r.v = x.v * (0.5 / r.a); return r; }
template <int N> GBC_JET_INLINE Jet<N> exp(const Jet<N>& x) { Jet<N> r; r.a = std::exp(x.a); r.v = r.a * x.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> log(const Jet<N>& x) { Jet<N> r; r.a = std::log(x.a); r.v = x.v * (1.0 / x.a); return r; }
template <int N> GBC_JET_INLINE Jet<N> sin(const Jet<N>& x) { Jet<N> r; r.a = std::sin(x.a); r.v = std::cos(x.a) * x.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> cos(const Jet<N>& x) { Jet<N> r; r.a = std::cos(x.a); r.v = -std::sin(x.a) * x.v; return r; }
template <int N> GBC_JET_INLINE Jet<N> atan(const Jet<N>& x) { Jet<N> r; r.a = std::atan(x.a); r.v = x.v * (1.0 / (1.0 + x.a * x.a)); return r; }
template <int N> GBC_JET_INLINE Jet<N> atan2(const Jet<N>& y, const Jet<N>& x) {
  Jet<N> r; r.a = std::atan2(y.a, x.a); const double inv = 1.0 / (x.a * x.a + y.a * y.a); r.v = (x.a * inv) * y.v - (y.a * inv) * x.v; return r;
}
template <int N> GBC_JET_INLINE Jet<N> abs(const Jet<N>& x) { return x.a < 0.0 ? -x : x; }
/// x^y for x > 0 with both arguments carrying derivatives.
template <int N> GBC_JET_INLINE Jet<N> pow(const Jet<N>& x, const Jet<N>& y) {
  // exp(y log x) with the chain rule folded: d = x^y (y/x dx + log(x) dy), two scaled adds.
  Jet<N> r;
  const double l = std::log(x.a);
  r.a = std::exp(y.a * l);
  r.v = (r.a * y.a / x.a) * x.v + (r.a * l) * y.v;
  return r;
}

/// The value of a double or of a jet, for branches in templated code.
inline double value_of(double x) { return x; }
template <int N> GBC_JET_INLINE double value_of(const Jet<N>& x) { return x.a; }

}  // namespace gbc
