#pragma once

#include <Eigen/Core>

#include "geometry/vertex_adjacency.h"

namespace gbc {

struct TaubinSmoothingOptions {
  int iterations = 20;    ///< lambda/mu pairs (each moves every vertex twice)
  double lambda = 0.5;    ///< shrinking step towards the neighbours' centroid, in (0, 1]
  double mu = -0.53;      ///< inflating step, < -lambda (pass band k = 1/lambda + 1/mu = 0.113: features wider than ~3 edges pass, vertex noise does not)
};

/// Taubin's (1995) lambda/mu smoothing with uniform neighbour weights: x += lambda (c - x),
/// then x += mu (c - x), c the centroid of the vertex's edge neighbours, `iterations` times.
/// A low-pass filter without the shrinkage of plain Laplacian smoothing: it removes noise at
/// the scale of an edge and keeps shapes a few edges wide. Isolated vertices do not move.
/// The result depends only on the connectivity and positions (no unit, no scale).
///
/// @param vertices  #V x 3 positions (any unit).
/// @param adjacency build_vertex_adjacency(faces, #V).
/// @return #V x 3 smoothed positions, same unit.
/// @throws std::invalid_argument on a size mismatch, iterations < 0, lambda outside (0, 1] or
///         mu >= -lambda.
Eigen::MatrixXd taubin_smooth(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const VertexAdjacency& adjacency, const TaubinSmoothingOptions& options = {});

}  // namespace gbc
