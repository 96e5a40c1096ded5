#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "superquadric/superquadric.h"

namespace gbc {

/// Points on a superquadric's surface, close to uniform in area (unlike the (eta, omega)
/// parametrisation, which crowds at the edges of box-like shapes and at tapered apexes).
///
/// Method: a fine parametric mesh of the deformed surface (make_superquadric_mesh, 48 x 96
/// bands), triangles drawn in proportion to their area, a uniform point in each drawn
/// triangle, then projected back onto the exact surface along its canonical ray (c /
/// radial_scale). The residual non-uniformity is that of the flat facets' area versus the true
/// surface's, well under a few per cent for the shapes the fitter meets.
///
/// @param superquadric the surface (world frame, m).
/// @param count number of points (>= 0).
/// @param seed  random seed: the same seed gives the same points.
/// @return count x 3 matrix of world points, m.
/// @throws std::invalid_argument if count < 0.
Eigen::MatrixXd sample_superquadric_surface(const Superquadric& superquadric, int count,
                                            std::uint32_t seed);

}  // namespace gbc
