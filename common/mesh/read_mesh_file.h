#pragma once

#include <Eigen/Core>
#include <string>

#include "mesh/length_unit.h"
#include "mesh/mesh_intake_error.h"

namespace gbc {

struct MeshLoadOptions;

/// A mesh file's triangles as the file holds them: coordinates in the file's own unit, nothing
/// welded, dropped or reoriented yet. What a client sends in a MeshRequest, and the input of
/// intake_mesh (which load_mesh applies next).
struct RawMesh {
  Eigen::MatrixXd vertices;          ///< #V x 3 positions in file units, every sub-mesh merged with its node transform
  Eigen::MatrixXi faces;             ///< #F x 3 zero-based indices into `vertices` (triangles only)
  std::string source;                ///< the path (or the client's name for the source), named in error messages
  std::string format;                ///< to_string(MeshFormat), e.g. "ply-binary"; empty when not read from a file
  LengthUnit declared_unit = LengthUnit::kAuto;  ///< the unit the file states (glTF: metres), kAuto if it states none
  std::string unit_statement;        ///< the file's text that stated it, empty if none
  long long input_vertices = -1;     ///< vertices the file declares, -1 when unknown
  long long input_faces = -1;        ///< polygons the file declares (before triangulation), -1 when unknown
  int non_triangle_primitives = 0;   ///< points and lines in the file, ignored
  int sub_meshes = 0;                ///< mesh instances merged (assimp meshes x node references)
};

/// Reads an OBJ, PLY (ascii/binary), STL (ascii/binary), OFF, glTF or GLB file into a RawMesh.
/// The bytes are first validated by scan_mesh_file (format by content, header counts against the
/// file size and the limits, numbers, finiteness, index ranges), so assimp never sees a hostile
/// header; then assimp (triangulating, validating) reads them and every sub-mesh is merged with
/// its node transform.
///
/// @param path    file to read; its extension helps detection but content decides.
/// @param options limits (max_vertices, max_faces, max_file_bytes); unit and orient are unused here.
/// @throws MeshIntakeError with one sentence naming the file, the cause and the offending values.
RawMesh read_mesh_file(const std::string& path, const MeshLoadOptions& options);

}  // namespace gbc
