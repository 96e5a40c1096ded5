#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>

#include "classify/handle_classifier.h"
#include "classify/mesh_handle.h"
#include "grasp/force_closure_certificate.h"
#include "grasp/grasp_planner.h"
#include "grasp/hand_grasp.h"
#include "grasp/hand_model.h"
#include "segmentation/mesh_segmentation.h"

namespace gbc {

/// What plan_object does: the whole pipeline of one object (segment -> fit -> classify -> plan
/// -> verify), the library call `gbc plan` and the services share.
struct PlanObjectOptions {
  MeshHandleOptions handle;            ///< segmentation (segment_chen) and fitter options
  GraspPlannerOptions planner;         ///< fingers, mu / edges, budgets, seed (part and finger_candidates are set here)
  std::optional<HandModel> hand;       ///< a hand model: plan_hand_grasp along the handle's fitted axis; none: free fingertips
  int approach_directions = 8;         ///< with a hand: HandGraspOptions::approach_directions
  int min_reachable = 3;               ///< with a hand: HandGraspOptions::min_reachable
  CertificateCheckOptions check;       ///< tolerances of the final verify_certificate
  /// Called at the start of each stage ("segmentation", "fitting", "classification", "planning",
  /// "verification") with a one-line description; may be empty. For progress reports only.
  std::function<void(const std::string& stage, const std::string& detail)> progress;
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

/// Outcome of plan_object. Expected failures (no grasp on the handle, a hand that cannot reach
/// it) are statuses in `grasp`, never exceptions.
struct PlanObjectResult {
  MeshHandle handle;                          ///< parts, fits, codes and the handle choice
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< volume centroid of the whole mesh, m (torque reference)
  std::vector<int> candidate_vertices;        ///< mesh vertex of each planner candidate row (the handle's vertices with a usable normal)
  GraspPlanResult grasp;                      ///< the plan; contacts in metres, object frame, outward normals, part = handle
  std::vector<int> contact_vertices;          ///< mesh vertex of each contact (same order as grasp.contacts)
  bool used_hand = false;                     ///< true when options.hand was given
  HandleAxis handle_axis;                     ///< the handle's fitted superquadric axis (centre, third rotation column)
  PalmPlacement palm;                         ///< with a hand: the placement of the grasp (or the best failed one)
  int placements_tried = 0;                   ///< with a hand: placements examined
  int placements_planned = 0;                 ///< with a hand: placements where every finger reached enough candidates
  CertificateCheck check;                     ///< verify_certificate of grasp.certificate (invalid when there is no grasp)
  PlanObjectTimings timings_ms;               ///< per stage

  /// A force-closure grasp whose certificate verified.
  bool certified() const { return grasp.status == GraspStatus::kForceClosure && grasp.has_certificate && check.valid; }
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
