#include "superquadric/superquadric_shape.h"

#include <algorithm>
#include <cmath>

namespace gbc {

std::string to_string(SuperquadricShape shape) {
  switch (shape) {
    case SuperquadricShape::kCuboid: return "cuboid";
    case SuperquadricShape::kEllipsoid: return "ellipsoid";
    case SuperquadricShape::kCylinder: return "cylinder";
    case SuperquadricShape::kTaperedCuboid: return "tapered_cuboid";
    case SuperquadricShape::kTaperedCylinder: return "tapered_cylinder";
    case SuperquadricShape::kBentCuboid: return "bent_cuboid";
    case SuperquadricShape::kBentCylinder: return "bent_cylinder";
  }
  return "unknown";
}

SuperquadricShape classify_shape(const Superquadric& sq, const ShapeClassThresholds& t) {
  const double e2_dual = std::min(sq.e2(), 2.0 - sq.e2());
  const bool round_section = e2_dual >= t.round_exponent;
  if (std::abs(sq.bend_angle()) > t.bend_angle) {
    return round_section ? SuperquadricShape::kBentCylinder : SuperquadricShape::kBentCuboid;
  }
  if (std::max(std::abs(sq.kx()), std::abs(sq.ky())) > t.taper) {
    return round_section ? SuperquadricShape::kTaperedCylinder : SuperquadricShape::kTaperedCuboid;
  }
  if (sq.e1() >= t.round_exponent) return SuperquadricShape::kEllipsoid;
  return round_section ? SuperquadricShape::kCylinder : SuperquadricShape::kCuboid;
}

}  // namespace gbc
