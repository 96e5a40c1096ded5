#pragma once

#include <Eigen/Core>
#include <string>

namespace gbc {

/// What `write_ply` puts in the file beyond positions and triangles.
struct PlyWriteOptions {
  bool binary = true;          ///< binary little-endian (compact, fast) or ascii (diffable)
  double scale = 1.0;          ///< factor applied to positions on output, e.g. 1000 to write mm
  bool colour_by_label = true; ///< add red/green/blue per vertex and face from the labels
};

/// Writes a triangle mesh as PLY, optionally with an integer `label` property per vertex and
/// per face (part labels) and per-vertex normals.
///
/// @param path           output file; overwritten.
/// @param vertices       #V x 3 positions, metres (multiplied by options.scale on output).
/// @param faces          #F x 3 zero-based indices.
/// @param vertex_labels  #V part labels, or empty for none.
/// @param face_labels    #F part labels, or empty for none.
/// @param normals        #V x 3 unit normals, or empty for none.
/// @throws std::invalid_argument if a label or normal array does not match the mesh size.
/// @throws std::runtime_error if the file cannot be written (message names the path).
void write_ply(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
               const Eigen::Ref<const Eigen::MatrixXi>& faces,
               const Eigen::Ref<const Eigen::VectorXi>& vertex_labels,
               const Eigen::Ref<const Eigen::VectorXi>& face_labels,
               const Eigen::Ref<const Eigen::MatrixXd>& normals,
               const PlyWriteOptions& options = {});

/// A distinct, stable display colour for part label `label` (negative labels are grey).
Eigen::Matrix<unsigned char, 3, 1> label_colour(int label);

}  // namespace gbc
