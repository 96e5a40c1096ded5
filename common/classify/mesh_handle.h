#pragma once

#include <Eigen/Core>
#include <vector>

#include "classify/handle_classifier.h"
#include "classify/part_model.h"
#include "segmentation/chen_segmentation.h"
#include "segmentation/mesh_segmentation.h"
#include "superquadric/fit_superquadric.h"

namespace gbc {

/// What find_mesh_handle does (thesis fig. 3.18 for an unseen object).
struct MeshHandleOptions {
  ChenSegmentationOptions segmentation;  ///< segment_chen options
  SuperquadricFitOptions fit;            ///< fitter options per part
  PartModelOptions part;                 ///< surface samples per part and the size bound (model_mesh_parts)
};

/// The handle of one mesh and every intermediate result.
struct MeshHandle {
  MeshSegmentation segmentation;             ///< the parts (labels ordered by decreasing area)
  std::vector<SuperquadricFitResult> fits;   ///< per part
  std::vector<Superquadric> coded;           ///< per part: the fit with sizes bounded by its points (bound_to_points)
  Eigen::MatrixXd codes;                     ///< 8 x S part codes (code_parts of `coded`)
  HandleChoice choice;                       ///< the tournament's handle and per-part scores
  double seconds_segmentation = 0.0;         ///< wall time of segment_chen
  double seconds_fitting = 0.0;              ///< wall time of every part fit
  double seconds_classification = 0.0;       ///< wall time of coding and the tournament
};

/// Segment -> fit -> classify in one process: segment_chen, one superquadric per part
/// (model_mesh_parts: fitted to points spread uniformly over the part's triangles, sizes bounded
/// by them), code_parts, HandleClassifier::choose; the same coding as the training features
/// (compute_training_features). A part whose fit has no answer (too few or flat points) is
/// still coded from the fitter's fallback model; it is reported in `fits`.
/// @param vertices #V x 3, m.  @param faces #F x 3, counter-clockwise from outside.
/// @throws std::invalid_argument on malformed arrays (see segment_chen).
MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, const HandleClassifier& classifier,
                            const MeshHandleOptions& options = {});

/// Same, on an existing segmentation of this mesh (e.g. from another segmenter);
/// options.segmentation is not used.
MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                            const Eigen::Ref<const Eigen::MatrixXi>& faces, MeshSegmentation segmentation,
                            const HandleClassifier& classifier, const MeshHandleOptions& options = {});

/// Same without the triangles: each part's superquadric is fitted to its vertices (sizes
/// bounded by them), which on CAD meshes with long thin triangles is not the coding the model
/// was trained with; prefer the overload with faces.
MeshHandle find_mesh_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices, MeshSegmentation segmentation,
                            const HandleClassifier& classifier, const SuperquadricFitOptions& fit = {});

}  // namespace gbc
