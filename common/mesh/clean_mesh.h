#pragma once

#include <Eigen/Core>

namespace gbc {

/// A cleaned triangle soup and what cleaning did to it.
struct CleanMeshResult {
  Eigen::MatrixXd vertices;        ///< #V' x 3 positions, same unit as the input
  Eigen::MatrixXi faces;           ///< #F' x 3 indices into `vertices`, input winding kept
  Eigen::VectorXi vertex_map;      ///< #V input vertex -> output vertex, -1 when dropped
  int welded_vertices = 0;         ///< input vertices merged into an earlier identical one
  int repeated_index_faces = 0;    ///< faces dropped because two corners are the same vertex (after welding)
  int zero_area_faces = 0;         ///< faces dropped because their corners are collinear (exactly zero area)
  int duplicate_faces = 0;         ///< faces dropped because an earlier face has the same vertex set
  int unreferenced_vertices = 0;   ///< vertices dropped because no kept face uses them (after welding)
};

/// Welds vertices at bit-identical positions (after -0 == +0), then drops faces that are
/// degenerate (repeated index or exactly zero area) or duplicate (same vertex set as an
/// earlier face, whatever the winding), then drops unreferenced vertices. Exact comparison
/// keeps it deterministic and never moves geometry; loaders that split vertices per face
/// (STL, assimp's PLY/OFF/OBJ importers) repeat positions bit-for-bit.
///
/// @param vertices #V x 3 finite positions (any unit).
/// @param faces    #F x 3 zero-based indices into `vertices`.
/// @throws std::invalid_argument if an index is outside [0, #V) or a shape is wrong.
CleanMeshResult clean_mesh(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                           const Eigen::Ref<const Eigen::MatrixXi>& faces);

}  // namespace gbc
