#pragma once

#include <Eigen/Core>
#include <vector>

#include "classify/handle_classifier.h"
#include "segmentation/chen_segmentation.h"
#include "segmentation/mesh_segmentation.h"
#include "superquadric/fit_superquadric.h"

namespace gbc {

/// What find_mesh_handle does (thesis fig. 3.18 for an unseen object).
struct MeshHandleOptions {
  ChenSegmentationOptions segmentation;  ///< segment_chen options
  SuperquadricFitOptions fit;            ///< fitter options per part
};

/// The handle of one mesh and every intermediate result.
struct MeshHandle {
  MeshSegmentation segmentation;             ///< the parts (labels ordered by decreasing area)
  std::vector<SuperquadricFitResult> fits;   ///< per part
  Eigen::MatrixXd codes;                     ///< 8 x S part codes (code_parts of the fits)
  HandleChoice choice;                       ///< the tournament's handle and per-part scores
  double seconds_segmentation = 0.0;         ///< wall time of segment_chen
  double seconds_fitting = 0.0;              ///< wall time of every part fit
  double seconds_classification = 0.0;       ///< wall time of coding and the tournament
};

/// Segment -> fit -> classify in one process: segment_chen, one superquadric per part (its
/// vertices), code_parts, HandleClassifier::choose. A part whose fit has no answer (too few or
/// flat points) is still coded from the fitter's fallback model; it is reported in `fits`.
/// @param vertices #V x 3, m.  @param faces #F x 3, counter-clockwise from outside.
/// @throws std::invalid_argument on malformed arrays (see segment_chen).
MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, const HandleClassifier& classifier,
                            const MeshHandleOptions& options = {});

/// Same, on an existing segmentation (e.g. from another segmenter).
MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices, MeshSegmentation segmentation,
                            const HandleClassifier& classifier, const SuperquadricFitOptions& fit = {});

}  // namespace gbc
