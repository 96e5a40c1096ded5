#include "superquadric/superquadric_parameter_error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gbc {
namespace {

struct Shape {
  Eigen::Vector3d a;
  double e1, e2, kx, ky, gamma;
};

SuperquadricParameterError compare(const Shape& t, const Shape& f) {
  SuperquadricParameterError e;
  e.size = ((f.a - t.a).cwiseAbs().cwiseQuotient(t.a)).maxCoeff();
  e.e1 = std::abs(f.e1 - t.e1);
  e.e2 = std::abs(f.e2 - t.e2);
  e.taper = std::max(std::abs(f.kx - t.kx), std::abs(f.ky - t.ky));
  e.bend_angle = std::abs(f.gamma - t.gamma);
  return e;
}

double badness(const SuperquadricParameterError& e) {
  return std::max({e.size / 0.01, e.e1 / 0.02, e.e2 / 0.02, e.taper / 0.02, e.bend_angle / 0.02});
}

}  // namespace

SuperquadricParameterError superquadric_parameter_error(const Superquadric& truth, const Superquadric& fit) {
  const Shape t{truth.size(), truth.e1(), truth.e2(), truth.kx(), truth.ky(), truth.bend_angle()};
  const Shape f{fit.size(), fit.e1(), fit.e2(), fit.kx(), fit.ky(), fit.bend_angle()};
  std::vector<Shape> variants{f};
  const bool undeformed = [](const Superquadric& s) {
    return s.kx() == 0.0 && s.ky() == 0.0 && s.k() == 0.0;
  }(truth) && std::abs(fit.kx()) < 0.05 && std::abs(fit.ky()) < 0.05 && std::abs(fit.bend_angle()) < 0.05;
  if (undeformed && std::abs(truth.e1() - truth.e2()) <= 0.1) {
    for (int shift = 1; shift < 3; ++shift) {
      Shape s = f;
      for (int i = 0; i < 3; ++i) s.a(i) = f.a((i + shift) % 3);
      variants.push_back(s);
    }
  }
  for (size_t i = 0, count = variants.size(); i < count; ++i) {
    Shape dual = variants[i];
    dual.e2 = 2.0 - dual.e2;
    const double mean = 0.5 * (dual.a.x() + dual.a.y());
    dual.a.x() = dual.a.y() = mean * std::pow(2.0, 0.5 * (1.0 - variants[i].e2));
    variants.push_back(dual);
  }
  for (size_t i = 0, count = variants.size(); i < count; ++i) {
    Shape swapped = variants[i];
    std::swap(swapped.a.x(), swapped.a.y());
    std::swap(swapped.kx, swapped.ky);
    variants.push_back(swapped);
  }
  for (size_t i = 0, count = variants.size(); i < count; ++i) {
    Shape flipped = variants[i];
    flipped.kx = -flipped.kx;
    flipped.ky = -flipped.ky;
    variants.push_back(flipped);
  }
  SuperquadricParameterError best = compare(t, variants.front());
  for (const Shape& v : variants) {
    const SuperquadricParameterError e = compare(t, v);
    if (badness(e) < badness(best)) best = e;
  }
  return best;
}

}  // namespace gbc
