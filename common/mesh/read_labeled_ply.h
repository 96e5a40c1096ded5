#pragma once

#include <string>

#include <Eigen/Core>

namespace gbc {

/// The vertices of a PLY file with their per-vertex part labels (as `gbc segment` and
/// write_ply write them). Assimp drops custom vertex properties, hence this reader.
struct LabeledPoints {
  Eigen::MatrixXd points;  ///< n x 3 vertex positions, in the file's units
  Eigen::VectorXi labels;  ///< n labels; all 0 when the file has no label property
  bool has_labels = false; ///< the file had a `label` (or Workshop Tools' `segmentation`) property
  std::string label_property;  ///< the property read as the label ("" when none)
};

/// Reads the vertex element of an ascii or binary little-endian PLY: x, y, z (any numeric
/// type) and, if present, the integer-valued property `label` (else `segmentation`, the Workshop
/// Tools Dataset's name). Other vertex properties and later elements (faces) are skipped. The
/// vertex element must come first (it does in every writer we know).
///
/// Guards against hostile headers: the vertex count must fit the file (binary: count x record
/// size <= bytes after the header; ascii: count <= bytes / 6), and at most max_vertices.
/// @throws MeshIntakeError (mesh/mesh_intake_error.h) naming the path and the problem, with the
///         matching code: file not found / unreadable / empty, unknown format (no PLY magic),
///         too large, header counts exceeding the file, non-finite coordinate, and malformed
///         for the rest (big-endian, missing x/y/z, list-typed vertex property, truncated data,
///         bad number).
LabeledPoints read_labeled_ply(const std::string& path, long long max_vertices = 50'000'000);

}  // namespace gbc
