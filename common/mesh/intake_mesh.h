#pragma once

#include "mesh/load_mesh.h"
#include "mesh/read_mesh_file.h"

namespace gbc {

/// The intake of gbc: turns triangles as a file or a client holds them into the cleaned,
/// oriented mesh in metres every stage works on. load_mesh is read_mesh_file followed by this,
/// and the segmenter service runs this on a MeshRequest's arrays, so the two see bit-identical
/// meshes for the same triangles.
///
/// In order: refuses what no later step could use (no vertex or triangle, fewer than the 4
/// non-degenerate triangles of the smallest closed surface, a non-finite
/// coordinate, an index out of range, more than the limits), cleans (clean_mesh: exact welding,
/// degenerate and duplicate triangles dropped), orients (orient_faces, when options.orient),
/// decides the unit (options.unit, else raw.declared_unit, else the bounding-box rule of
/// length_unit.h), scales to metres, describes (describe_mesh) and computes area-weighted vertex
/// normals.
///
/// @param raw     triangles in raw.declared_unit or options.unit; raw.source names them in messages.
/// @param options unit, limits and orientation (max_file_bytes is not used).
/// @throws MeshIntakeError (kNoTriangles, kNonFiniteCoordinates, kIndexOutOfRange, kTooLarge)
///         with one sentence naming the source, the cause and the offending values.
LoadedMesh intake_mesh(const RawMesh& raw, const MeshLoadOptions& options = {});

}  // namespace gbc
