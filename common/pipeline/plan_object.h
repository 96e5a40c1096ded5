#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>

#include "classify/handle_classifier.h"
#include "classify/mesh_handle.h"
#include "pipeline/plan_on_handle.h"
#include "segmentation/mesh_segmentation.h"

namespace gbc {

/// What plan_object does: the whole pipeline of one object (segment -> fit -> classify -> plan
/// -> verify), the library call `gbc plan` and the services share. The planning fields
/// (planner, hand, approach_directions, min_reachable, check, progress) are HandlePlanOptions'.
struct PlanObjectOptions : HandlePlanOptions {
  MeshHandleOptions handle;            ///< segmentation (segment_chen) and fitter options
};

/// Wall time of each stage, milliseconds.
struct PlanObjectTimings {
  double mass_properties = 0.0;  ///< centre of mass (volume centroid)
  double segmentation = 0.0;     ///< segment_chen (0 when a segmentation was given)
  double fitting = 0.0;          ///< one superquadric per part
  double classification = 0.0;   ///< part codes and the tournament
  double planning = 0.0;         ///< candidate wrenches, search and Ferrari-Canny quality
  double verification = 0.0;     ///< verify_certificate
  double total = 0.0;            ///< the whole call
};

/// Outcome of plan_object: the planning fields are HandlePlan's (contacts, certificate check,
/// hand placement). Expected failures (no grasp on the handle, a hand that cannot reach it) are
/// statuses in `grasp`, never exceptions.
struct PlanObjectResult : HandlePlan {
  MeshHandle handle;                          ///< parts, fits, codes and the handle choice
  PlanObjectTimings timings_ms;               ///< per stage
};

/// Segment (segment_chen with options.handle.segmentation) -> fit -> classify (find_mesh_handle)
/// -> plan on the handle part's vertices with their outward normals about the object's centre of
/// mass (plan_grasp, or plan_hand_grasp with options.hand and the handle's superquadric axis)
/// -> verify_certificate. Deterministic under options.planner.seed.
/// @param vertices #V x 3, metres.  @param faces #F x 3, counter-clockwise from outside (closed for
///        a meaningful centre of mass).  @param normals #V x 3 outward vertex normals (LoadedMesh::normals);
///        rows that are zero or non-finite are not used as candidates.
/// @throws std::invalid_argument on malformed arrays or invalid planner / hand options.
PlanObjectResult plan_object(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Ref<const Eigen::MatrixXi>& faces,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals, const HandleClassifier& classifier,
                             const PlanObjectOptions& options = {});

/// Same, on an existing segmentation (another segmenter, or the segmenter service's answer);
/// options.handle.segmentation is not used and timings_ms.segmentation is the segmentation's own
/// diagnostics.seconds_total.
PlanObjectResult plan_object(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Ref<const Eigen::MatrixXi>& faces,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals, MeshSegmentation segmentation,
                             const HandleClassifier& classifier, const PlanObjectOptions& options = {});

}  // namespace gbc
