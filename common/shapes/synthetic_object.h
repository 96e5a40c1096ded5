#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "shapes/gaussian_noise.h"
#include "superquadric/superquadric.h"

namespace gbc {

/// Resolution and noise of a generated object.
struct SyntheticObjectOptions {
  int target_vertices = 0;    ///< vertex count aimed at (within ~3 %; thin parts may need more); 0: the object's default
  double cell_size = 0.0;     ///< meshing grid cell, m; > 0 overrides target_vertices
  double noise_sigma = 0.0;   ///< standard deviation of Gaussian vertex noise, m (0: exact surface)
  NoiseDirection noise_direction = NoiseDirection::kNormal;  ///< noise along vertex normals or isotropic
  std::uint64_t seed = 1;     ///< noise seed: the same seed gives the same mesh
};

/// A synthetic watertight object with its ground truth: which part every vertex and face
/// belongs to, and the superquadrics it was built from.
struct SyntheticObject {
  std::string name;                     ///< what it is, e.g. "mug"
  TriangleMesh mesh;                    ///< closed, outward-wound, metres
  Eigen::VectorXi vertex_labels;        ///< #V part index in [0, parts.size())
  Eigen::VectorXi face_labels;          ///< #F part index (majority of the face's vertices)
  std::vector<std::string> part_names;  ///< part_names[i] names label i, e.g. "handle"
  std::vector<Superquadric> parts;      ///< parts[i] is label i's model, in the mesh frame
};

/// Meshes the implicit union of superquadrics into one object (mesh_superquadric_union: creases
/// at the junctions, labels from the part each vertex lies on), then applies the noise option.
///
/// @param name       object name, copied into the result.
/// @param parts      the superquadrics, world frame, m (at least one).
/// @param part_names one name per part.
/// @param options    resolution (default target 6,000 vertices) and noise.
/// @throws std::invalid_argument if the name count differs from the part count, or on invalid
///         options (message names the value).
SyntheticObject make_superquadric_assembly(std::string name, std::vector<Superquadric> parts,
                                           std::vector<std::string> part_names,
                                           const SyntheticObjectOptions& options = {});

/// Throws std::invalid_argument if target_vertices < 0, cell_size < 0 or non-finite, or
/// noise_sigma < 0 or non-finite; the message names the field and value.
void check_synthetic_object_options(const SyntheticObjectOptions& options);

}  // namespace gbc
