#pragma once

#include <string>

#include "config/plan_options_yaml.h"
#include "gbc/GraspResult.h"
#include "gbc/HandleChoice.h"
#include "gbc/SegmentedMesh.h"

namespace gbc::services {

/// The planner's options for one request: `config` resolved for the mesh (torque length
/// auto) with the request's GraspOptions on top (finger_count, friction_coefficient, cone_edges,
/// seed and max_attempts when non-zero; use_hand_model keeps the configured hand, otherwise
/// fingertips are free).
/// @param vertices #V x 3, m.
/// @throws std::invalid_argument when the request asks for something the planner cannot do
///         (a hand when none is configured, a finger count that contradicts the hand, options
///         check_grasp_planner_options refuses), naming the value.
HandlePlanOptions request_plan_options(const PlannerConfig& config, const gbc::msg::GraspOptions& request,
                                       const Eigen::Ref<const Eigen::MatrixXd>& vertices);

/// The planner's work on one request (no DDS): joins the segmented mesh and the handle choice,
/// recomputes the mesh's outward normals in double (as the intake does), and plans on the
/// handle (plan_on_handle), as plan_object does in one process. A failed input becomes the
/// result with its status, stage and sentence; refused options give STATUS_INVALID_INPUT and any
/// other exception STATUS_INTERNAL_ERROR. Identity fields are copied, the trace's segment, fit and
/// classify records too (trace.plan and total_ms are the caller's). Never throws.
void plan_request(const gbc::msg::SegmentedMesh& mesh, const gbc::msg::HandleChoice& choice,
                  const PlannerConfig& config, gbc::msg::GraspResult& out);

/// The result of a request that cannot be planned (a timeout, a missing input): the status,
/// stage, reason and sentence, identity fields from whichever input is there.
void fail_request(const std::string& request_id, const std::string& object_id, long long stamp_ns,
                  gbc::msg::ResultStatus status, gbc::msg::PipelineStage stage, const std::string& reason,
                  const std::string& message, gbc::msg::GraspResult& out);

}  // namespace gbc::services
