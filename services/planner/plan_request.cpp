#include "planner/plan_request.h"

#include "dds/grasp_result_convert.h"
#include "dds/part_models_convert.h"
#include "dds/segmented_mesh_convert.h"
#include "mesh/vertex_normals.h"
#include "pipeline/plan_on_handle.h"

namespace gbc::services {

HandlePlanOptions request_plan_options(const PlannerConfig& config, const gbc::msg::GraspOptions& request,
                                       const Eigen::Ref<const Eigen::MatrixXd>& vertices) {
  HandlePlanOptions o = resolve_plan_options(config, vertices);
  if (!request.use_hand_model()) {
    o.hand.reset();
  } else if (!o.hand) {
    throw std::invalid_argument("the request asks for the hand model, but this planner has no hand configured (planner.hand)");
  }
  if (request.finger_count() > 0) {
    if (o.hand && static_cast<size_t>(request.finger_count()) != o.hand->fingers.size()) {
      throw std::invalid_argument("the request asks for " + std::to_string(request.finger_count()) +
                                  " fingers, the hand '" + o.hand->name + "' has " +
                                  std::to_string(o.hand->fingers.size()));
    }
    o.planner.fingers = request.finger_count();
  }
  if (o.hand) o.planner.fingers = static_cast<int>(o.hand->fingers.size());
  if (request.friction_coefficient() != 0.0) o.planner.wrenches.mu = request.friction_coefficient();
  if (request.cone_edges() > 0) o.planner.wrenches.edges = request.cone_edges();
  if (request.seed() > 0) o.planner.seed = request.seed();
  if (request.max_attempts() > 0) o.planner.max_first_draws = request.max_attempts();
  check_grasp_planner_options(o.planner);
  return o;
}

void fail_request(const std::string& request_id, const std::string& object_id, long long stamp_ns,
                  gbc::msg::ResultStatus status, gbc::msg::PipelineStage stage, const std::string& reason,
                  const std::string& message, gbc::msg::GraspResult& out) {
  out.request_id(request_id);
  out.object_id(object_id);
  out.stamp_ns(stamp_ns);
  dds::fill_failed_grasp_result(status, stage, reason, message, out);
}

void plan_request(const gbc::msg::SegmentedMesh& mesh, const gbc::msg::HandleChoice& choice,
                  const PlannerConfig& config, gbc::msg::GraspResult& out) {
  out.request_id(choice.request_id());
  out.object_id(choice.object_id());
  out.stamp_ns(choice.stamp_ns());
  out.trace(choice.trace());
  out.unit_scale(mesh.unit_scale());
  out.model_version(choice.model_version());
  if (choice.status() != gbc::msg::STATUS_OK) {
    dds::fill_failed_grasp_result(choice.status(), choice.failed_stage(), choice.reason(), choice.message(), out);
    return;
  }
  try {
    const dds::StageMesh m = dds::stage_mesh_from(mesh);
    HandlePlanOptions options;
    try {
      options = request_plan_options(config, mesh.options(), m.vertices);
    } catch (const std::invalid_argument& e) {
      dds::fill_failed_grasp_result(gbc::msg::STATUS_INVALID_INPUT, gbc::msg::STAGE_PLAN, "invalid-options", e.what(), out);
      return;
    }
    const Eigen::MatrixXd normals = compute_vertex_normals(m.vertices, m.faces);
    const int handle = choice.handle_part_id();
    if (handle >= m.parts || static_cast<size_t>(handle) >= choice.parts().size()) {
      throw std::invalid_argument("the handle choice names part " + std::to_string(handle) + " of " +
                                  std::to_string(m.parts));
    }
    // The handle's vertices in ascending order, as MeshPart::vertices lists them in process.
    std::vector<int> handle_vertices;
    for (Eigen::Index v = 0; v < m.labels.size(); ++v) {
      if (m.labels(v) == handle) handle_vertices.push_back(static_cast<int>(v));
    }
    const Superquadric handle_model = dds::superquadric_from(choice.parts()[static_cast<size_t>(handle)].parameters());
    const HandlePlan plan =
        plan_on_handle(m.vertices, m.faces, normals, handle, handle_vertices, handle_model, options);
    dds::GraspResultContext context;
    context.handle = handle;
    context.model_version = choice.model_version();
    context.unit_scale = mesh.unit_scale();
    if (options.hand) context.hand_name = options.hand->name;
    for (size_t p = 0; p < choice.parts().size(); ++p) {
      gbc::msg::PartReport r;
      r.part_id(static_cast<uint16_t>(p));
      r.shape(choice.parts()[p].shape());
      r.fit_status(choice.parts()[p].fit_status());
      r.score(p < choice.scores().size() ? choice.scores()[p].score() : 0.0);
      r.vertex_count(p < mesh.parts().size() ? mesh.parts()[p].vertex_count() : 0u);
      context.parts.push_back(r);
    }
    dds::fill_grasp_result(plan, options, context, out);
    gbc::msg::PipelineTrace trace = out.trace();
    trace.plan().steps(dds::plan_step_timings(plan));
    out.trace(trace);
  } catch (const std::exception& e) {
    dds::fill_failed_grasp_result(gbc::msg::STATUS_INTERNAL_ERROR, gbc::msg::STAGE_PLAN, "internal-error",
                                  std::string("planner: ") + e.what(), out);
  }
}

}  // namespace gbc::services
