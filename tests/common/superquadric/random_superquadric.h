#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "superquadric/superquadric.h"

namespace gbc::test {

// Random parameters inside the model's one-to-one range: sizes in [0.5, 2.5], exponents in
// [e_min, e_max], and when deformed |taper| <= 0.8, bending angle k * a3 <= 1.2 rad and
// k * (largest cross-section extent) <= 0.6; random rotation, translation in [-2, 2]^3.
inline SuperquadricParameters random_superquadric_parameters(std::mt19937& rng, bool deform,
                                                             double e_min, double e_max) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(0.5 + 2.0 * unit(rng), 0.5 + 2.0 * unit(rng), 0.5 + 2.0 * unit(rng));
  p.e1 = e_min + (e_max - e_min) * unit(rng);
  p.e2 = e_min + (e_max - e_min) * unit(rng);
  if (deform) {
    p.kx = -0.8 + 1.6 * unit(rng);
    p.ky = -0.8 + 1.6 * unit(rng);
    const double extent = 1.8 * std::max(p.size.x(), p.size.y());
    p.k = std::min(1.2 / p.size.z(), 0.6 / extent) * unit(rng);
    p.alpha = -M_PI + 2.0 * M_PI * unit(rng);
  }
  p.rotation = Eigen::Quaterniond(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5)
                   .normalized()
                   .toRotationMatrix();
  p.translation = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 4.0 - Eigen::Vector3d::Constant(2.0);
  return p;
}

}  // namespace gbc::test
