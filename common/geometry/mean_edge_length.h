#pragma once

#include <Eigen/Core>

#include "geometry/vertex_adjacency.h"

namespace gbc {

/// Mean length of the mesh's unique edges (each edge once, however many faces share it), in
/// metres; 0 when the mesh has no edge. The length scale that makes ring features scale-free.
///
/// @param vertices   #V x 3 positions, metres.
/// @param adjacency  from build_vertex_adjacency() on the same mesh (its #V must match).
/// @throws std::invalid_argument on a vertex count mismatch or non-finite coordinates.
double mean_edge_length(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                        const VertexAdjacency& adjacency);

/// Same, building the adjacency from `faces` (#F x 3 zero-based indices).
double mean_edge_length(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                        const Eigen::Ref<const Eigen::MatrixXi>& faces);

}  // namespace gbc
