#pragma once

#include <Eigen/Core>
#include <string>

#include "mesh/length_unit.h"
#include "mesh/mesh_intake_error.h"
#include "mesh/mesh_report.h"
#include "mesh/triangle_mesh.h"

namespace gbc {

/// Options of load_mesh.
struct MeshLoadOptions {
  LengthUnit unit = LengthUnit::kAuto;     ///< unit of the file's coordinates; kAuto: rule in length_unit.h
  long long max_vertices = 5'000'000;      ///< refuse (kTooLarge) more vertices, declared or delivered
  long long max_faces = 5'000'000;         ///< refuse (kTooLarge) more faces (polygons declared, triangles delivered)
  long long max_file_bytes = 1LL << 30;    ///< refuse (kTooLarge) files above this many bytes (1 GiB)
  bool orient = true;                      ///< make windings consistent and outward (orient_faces)
};

/// What cleaning changed between assimp's output and the returned mesh.
struct MeshCleaningDiagnostics {
  int welded_vertices = 0;          ///< vertices merged into an identical one (also across sub-meshes)
  int repeated_index_faces = 0;     ///< triangles dropped: two corners on the same vertex
  int zero_area_faces = 0;          ///< triangles dropped: collinear corners
  int duplicate_faces = 0;          ///< triangles dropped: same vertex set as an earlier one
  int unreferenced_vertices = 0;    ///< vertices dropped: used by no kept triangle
  int non_triangle_primitives = 0;  ///< points and lines in the file, ignored
  int sub_meshes = 0;               ///< mesh instances merged (assimp meshes x node references)
  int flipped_faces = 0;            ///< triangles whose winding was reversed to orient them
  int orientation_patches = 0;      ///< edge-connected patches orient_faces found
  int cavity_patches = 0;           ///< closed patches inside others, wound inward
};

/// A loaded, cleaned mesh and what the intake learnt about it.
struct LoadedMesh {
  TriangleMesh mesh;               ///< metres; welded, degenerate/duplicate-free, oriented outward
  Eigen::MatrixXd normals;         ///< #V x 3 area-weighted unit vertex normals (outward when closed)
  MeshReport report;               ///< counts, topology, geometry, unit decision
  MeshCleaningDiagnostics cleaning;  ///< what cleaning changed
};

/// Loads an OBJ, PLY (ascii/binary), STL (ascii/binary), OFF, glTF or GLB file: read_mesh_file
/// (validated bytes, then assimp, sub-meshes merged) followed by intake_mesh (clean_mesh,
/// orient_faces, unit decision, metres, describe_mesh, vertex normals). assimp's own
/// JoinIdenticalVertices is not used: it compares normals and UVs and merges within an
/// absolute 1e-5, whereas clean_mesh welds exact positions of the merged mesh.
///
/// @param path    file to read; its extension helps detection but content decides.
/// @param options unit, limits and orientation.
/// @throws MeshIntakeError (code() says the cause, exit_status() maps it) with one sentence
///         naming the file, the cause and the offending values. Never crashes on bad input.
LoadedMesh load_mesh(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace gbc
