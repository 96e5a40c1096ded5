#pragma once

#include <Eigen/Core>

#include "gbc/SegmentedMesh.h"
#include "mesh/load_mesh.h"
#include "pipeline/segment_mesh.h"
#include "segmentation/mesh_segmentation.h"

namespace gbc::dds {

/// The segmenter's answer for a request: the cleaned mesh in the request's units (so that every
/// reader recomputes bit-identical metres, see SegmentedMesh.idl), per-vertex labels, parts,
/// adjacency and the mesh's mass properties. Identity fields (request_id, ...) and the trace are
/// the caller's; status is set to OK.
void fill_segmented_mesh(const LoadedMesh& mesh, const MeshSegmentation& segmentation, SegmentationMethod method,
                         gbc::msg::SegmentedMesh& out);

/// What the fitter and the planner work on, rebuilt from a SegmentedMesh.
struct StageMesh {
  Eigen::MatrixXd vertices;   ///< #V x 3, m (the float coordinates times unit_scale, in double)
  Eigen::MatrixXi faces;      ///< #F x 3
  Eigen::VectorXi labels;     ///< #V part labels in [0, parts)
  int parts = 0;              ///< number of parts (SegmentedMesh.parts)
  double unit_scale = 1.0;    ///< metres per request unit
};

/// @throws std::invalid_argument when the arrays disagree (lengths, indices, labels out of
///         range, a non-positive unit_scale), naming the offending values.
StageMesh stage_mesh_from(const gbc::msg::SegmentedMesh& sample);

}  // namespace gbc::dds
