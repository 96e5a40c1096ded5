#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grasp/force_closure_certificate.h"
#include "grasp/grasp_planner.h"
#include "grasp/hand_grasp.h"
#include "grasp/hand_model.h"
#include "superquadric/superquadric.h"

namespace gbc {

/// What plan_on_handle does: the planning stage of the pipeline (thesis 4.4 and 5.3.2), given
/// the handle that segmentation, fitting and classification chose.
struct HandlePlanOptions {
  GraspPlannerOptions planner;         ///< fingers, mu / edges, budgets, seed (part and finger_candidates are set here)
  std::optional<HandModel> hand;       ///< a hand model: plan_hand_grasp along the handle's fitted axis; none: free fingertips
  int approach_directions = 8;         ///< with a hand: HandGraspOptions::approach_directions
  int min_reachable = 3;               ///< with a hand: HandGraspOptions::min_reachable
  int surface_samples = 1000;          ///< points spread over the handle's faces (sample_faces, about sqrt(handle area / this) apart) join its vertices as candidates: CAD meshes put vertices only where the surface bends, and a straight handle may have none between its ends; only faces larger than that spacing squared get any, so dense meshes gain few; 0: vertices only
  CertificateCheckOptions check;       ///< tolerances of the final verify_certificate
  /// Called at the start of each stage ("segmentation", "fitting", "classification", "planning",
  /// "verification") with a one-line description; may be empty. For progress reports only.
  std::function<void(const std::string& stage, const std::string& detail)> progress;
};

/// Outcome of plan_on_handle. No grasp (too few candidates, none found, a hand that cannot reach
/// the handle) is a status in `grasp`, never an exception.
struct HandlePlan {
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< volume centroid of the whole mesh, m (torque reference)
  Eigen::MatrixXd candidate_positions;        ///< #C x 3 planner candidates, m, object frame: the handle's vertices with a usable normal, then the points sampled on its faces, none hidden
  Eigen::MatrixXd candidate_normals;          ///< #C x 3 their outward unit normals (a vertex's given normal; a sample's face normal)
  std::vector<int> candidate_vertices;        ///< #C mesh vertex of each candidate row, -1 for a point sampled on a face
  std::vector<int> candidate_faces;           ///< #C face a sampled candidate lies on, -1 for a vertex
  int vertex_candidates = 0;                  ///< candidates that are vertices (the first rows)
  int hidden_vertices = 0;                    ///< handle vertices left out because they lie inside another closed component (hidden_faces)
  int hidden_samples = 0;                     ///< points sampled on the handle's faces left out for the same reason
  GraspPlanResult grasp;                      ///< the plan; contacts in metres, object frame, outward normals, part = handle
  std::vector<int> contact_vertices;          ///< mesh vertex of each contact (same order as grasp.contacts), -1 for a sampled point
  std::vector<int> contact_faces;             ///< face of each contact that is a sampled point, -1 for a vertex
  bool used_hand = false;                     ///< true when options.hand was given
  HandleAxis handle_axis;                     ///< the handle's fitted superquadric axis (handle_axis_of)
  PalmPlacement palm;                         ///< with a hand: the placement of the grasp (or the best failed one)
  int placements_tried = 0;                   ///< with a hand: placements examined
  int placements_planned = 0;                 ///< with a hand: placements where every finger reached enough candidates
  CertificateCheck check;                     ///< verify_certificate of grasp.certificate (invalid when there is no grasp)
  double mass_properties_ms = 0.0;            ///< wall time of the centre of mass
  double planning_ms = 0.0;                   ///< wall time of candidates, search and quality
  double verification_ms = 0.0;               ///< wall time of verify_certificate

  /// A force-closure grasp whose certificate verified.
  bool certified() const { return grasp.status == GraspStatus::kForceClosure && grasp.has_certificate && check.valid; }
};

/// Plans on the handle: candidates are the handle part's vertices with a usable outward normal,
/// and points sampled on its faces (those whose three corners are handle vertices;
/// options.surface_samples), that are not hidden (inside the volume of another closed component of the mesh, hidden_faces:
/// a hammer handle's end inside the head, where no finger can go), wrenches are taken about the object's centre of mass (volume centroid of the whole mesh);
/// plan_grasp, or plan_hand_grasp with options.hand and the handle model's axis; then
/// verify_certificate. Deterministic under options.planner.seed.
/// @param vertices       #V x 3, m.  @param faces #F x 3, counter-clockwise from outside (closed for
///                       a meaningful centre of mass).
/// @param normals        #V x 3 outward unit vertex normals; rows that are zero or non-finite are not candidates.
/// @param handle         label of the handle part, or -1 when there is none (then: no grasp).
/// @param handle_vertices the handle part's mesh vertices (MeshPart::vertices).
/// @param handle_model   the handle's fitted superquadric (its axis orients the hand).
/// @throws std::invalid_argument on malformed arrays, a vertex index out of range, or invalid
///         planner / hand options.
HandlePlan plan_on_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                          const Eigen::Ref<const Eigen::MatrixXi>& faces,
                          const Eigen::Ref<const Eigen::MatrixXd>& normals, int handle,
                          const std::vector<int>& handle_vertices, const Superquadric& handle_model,
                          const HandlePlanOptions& options = {});

/// The axis the hand approaches along (5.3.2): the handle's fitted superquadric's long axis - its z
/// axis when bent or when a3 is the largest semi-axis, else the local axis of the largest - through
/// the fit's centre, or through the candidates' centroid when that centre lies outside their
/// bounding box grown by a tenth of its diagonal (a poor fit of a flat handle).
/// @param candidates #C x 3 the handle's candidate points, m (may be empty: the fit's centre).
HandleAxis handle_axis_of(const Superquadric& handle_model, const Eigen::Ref<const Eigen::MatrixXd>& candidates);

/// The checks plan_on_handle makes before any work: planner and hand options, array shapes.
/// @throws std::invalid_argument naming the offending value.
void check_plan_inputs(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                       const Eigen::Ref<const Eigen::MatrixXd>& normals, const HandlePlanOptions& options);

}  // namespace gbc
