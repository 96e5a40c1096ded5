#pragma once

#include <string>

#include "superquadric/superquadric.h"

namespace gbc {

/// The seven part shapes of thesis fig. 3.15 / appendix B.1, spanned by e1, e2 in {0.1, 1} plus
/// tapering and bending.
enum class SuperquadricShape {
  kCuboid,           ///< square profile and cross-section, straight
  kEllipsoid,        ///< round profile (e1 round), straight and untapered
  kCylinder,         ///< square profile (flat ends), round cross-section, straight
  kTaperedCuboid,    ///< tapered, square cross-section
  kTaperedCylinder,  ///< tapered, round cross-section
  kBentCuboid,       ///< bent, square cross-section
  kBentCylinder,     ///< bent, round cross-section
};

/// "cuboid", "ellipsoid", "cylinder", "tapered_cuboid", "tapered_cylinder", "bent_cuboid",
/// "bent_cylinder".
std::string to_string(SuperquadricShape shape);

/// The thresholds of classify_shape; the defaults sit half-way between the thesis'
/// representative values (e = 0.1 square, e = 1 round; no deformation versus the clearly
/// tapered / bent training parts).
struct ShapeClassThresholds {
  double round_exponent = 0.55;  ///< e >= this (after the e2 duality, below) is "round"; midpoint of 0.1 and 1
  double taper = 0.15;           ///< max(|kx|, |ky|) above this is "tapered" (the ends differ by >= 15 % of a)
  double bend_angle = 0.175;     ///< bend_angle() above this (rad, 10 degrees) is "bent"
};

/// The shape class of a superquadric, decided in this order:
///  1. bent if bend_angle() > thresholds.bend_angle, else tapered if max(|kx|, |ky|) >
///     thresholds.taper, else rigid (bending wins: the thesis has no bent-and-tapered class);
///  2. the cross-section is round if e2' >= round_exponent with e2' = min(e2, 2 - e2): an e2 near
///     2 is a square turned by 45 degrees (the e2 duality of Liu et al., CVPR 2022), so square;
///  3. rigid parts with a round profile (e1 >= round_exponent; e1 > 1 pinched shapes included)
///     are ellipsoids whatever e2; otherwise cylinder (round cross-section) or cuboid.
///  Deformed parts are cylinders or cuboids by their cross-section only.
SuperquadricShape classify_shape(const Superquadric& superquadric,
                                 const ShapeClassThresholds& thresholds = {});

}  // namespace gbc
