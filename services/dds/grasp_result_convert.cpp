#include "dds/grasp_result_convert.h"

#include <cstdio>

namespace gbc::dds {

namespace {

std::array<double, 3> array3(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

gbc::msg::WrenchRef wrench_ref(const WrenchId& id) {
  gbc::msg::WrenchRef r;
  r.finger(static_cast<uint16_t>(id.finger));
  r.edge(static_cast<int16_t>(id.edge == WrenchId::kNormalWrench ? -1 : id.edge));
  return r;
}

WrenchId wrench_id(const gbc::msg::WrenchRef& r) {
  WrenchId id;
  id.finger = r.finger();
  id.edge = r.edge() < 0 ? WrenchId::kNormalWrench : r.edge();
  return id;
}

}  // namespace

void fill_grasp_result(const HandlePlan& plan, const HandlePlanOptions& options, const GraspResultContext& context,
                       gbc::msg::GraspResult& out) {
  const GraspPlanResult& g = plan.grasp;
  const WrenchOptions& w = options.planner.wrenches;
  const bool found = g.status == GraspStatus::kForceClosure;
  if (plan.certified()) {
    out.status(gbc::msg::STATUS_OK);
    out.failed_stage(gbc::msg::STAGE_NONE);
    out.reason("none");
    char text[160];
    std::snprintf(text, sizeof text, "%zu-finger force-closure grasp on part %d (the handle), Ferrari-Canny %.4g",
                  g.contacts.size(), context.handle, g.ferrari_canny);
    out.message(text);
  } else if (found) {
    out.status(gbc::msg::STATUS_INTERNAL_ERROR);
    out.failed_stage(gbc::msg::STAGE_PLAN);
    out.reason("unverified_certificate");
    out.message("the planner's force-closure grasp did not verify: " + plan.check.reason);
  } else {
    out.status(gbc::msg::STATUS_NO_GRASP);
    out.failed_stage(gbc::msg::STAGE_PLAN);
    out.reason(gbc::to_string(g.reason));
    out.message(g.why);
  }
  out.handle_part_id(static_cast<int16_t>(context.handle));
  out.handle_axis_point(array3(plan.handle_axis.point));
  const double axis_norm = plan.handle_axis.direction.norm();
  out.handle_axis_direction(array3(axis_norm > 0 ? Eigen::Vector3d(plan.handle_axis.direction / axis_norm)
                                                 : Eigen::Vector3d::UnitZ()));
  out.candidate_count(static_cast<uint32_t>(plan.candidate_vertices.size()));
  out.model_version(context.model_version);
  out.parts(context.parts);

  std::vector<gbc::msg::Contact> contacts;
  if (found) {
    for (size_t i = 0; i < g.contacts.size(); ++i) {
      gbc::msg::Contact c;
      c.position(array3(g.contacts[i].position()));
      c.normal(array3(g.contacts[i].normal()));
      c.part_id(static_cast<uint16_t>(g.contacts[i].part() < 0 ? 0 : g.contacts[i].part()));
      const int v = i < plan.contact_vertices.size() ? plan.contact_vertices[i] : -1;
      c.vertex_index(v < 0 ? 0xffffffffu : static_cast<uint32_t>(v));
      contacts.push_back(c);
    }
  }
  out.contacts(std::move(contacts));
  gbc::msg::GraspQuality q;
  q.basis_quality(found ? g.basis_quality : 0.0);
  q.ferrari_canny(found && std::isfinite(g.ferrari_canny) ? g.ferrari_canny : 0.0);
  out.quality(q);

  gbc::msg::ForceClosureCertificate c;
  c.force_closure(found && g.has_certificate);
  c.friction_coefficient(w.mu);
  c.cone_edges(static_cast<uint16_t>(w.edges));
  c.center_of_mass(array3(plan.center_of_mass));
  c.torque_scale(w.torque_length);
  if (found && g.has_certificate) {
    std::array<gbc::msg::WrenchRef, 6> basis;
    for (size_t k = 0; k < 6; ++k) basis[k] = wrench_ref(g.certificate.basis[k]);
    c.basis(basis);
    c.gamma(wrench_ref(g.certificate.gamma));
    std::array<double, 6> beta;
    for (int k = 0; k < 6; ++k) beta[static_cast<size_t>(k)] = g.certificate.coefficients(k);
    c.coefficients(beta);
  }
  c.verified(plan.check.valid);
  c.check_reason(plan.check.reason);
  c.hadamard_ratio(plan.check.hadamard_ratio);
  c.max_coefficient(plan.check.max_coefficient);
  c.residual(plan.check.residual);
  out.certificate(c);

  gbc::msg::HandPlacement h;
  if (plan.used_hand) {
    h.name(context.hand_name);
    h.placements_tried(static_cast<uint32_t>(plan.placements_tried));
    h.placements_planned(static_cast<uint32_t>(plan.placements_planned));
    h.palm_origin(array3(plan.palm.origin));
    h.palm_approach(array3(plan.palm.rotation.col(2)));
    h.palm_x(array3(plan.palm.rotation.col(0)));
  }
  out.hand(h);
  gbc::msg::SearchReport s;
  s.first_draws(static_cast<uint64_t>(g.first_draws));
  s.rejected_geometry(static_cast<uint64_t>(g.rejected_geometry));
  s.rejected_threshold(static_cast<uint64_t>(g.rejected_threshold));
  s.nth_tests(static_cast<uint64_t>(g.nth_tests));
  s.grasps_found(static_cast<uint32_t>(g.grasps_found));
  s.elapsed_ms(g.elapsed_ms);
  out.search(s);
  out.unit_scale(context.unit_scale);
  out.finger_count(static_cast<uint16_t>(options.hand ? options.hand->fingers.size() : options.planner.fingers));
  out.seed(options.planner.seed);
}

std::vector<gbc::msg::StepTiming> plan_step_timings(const HandlePlan& plan) {
  std::vector<gbc::msg::StepTiming> steps(3);
  steps[0].name("mass_properties");
  steps[0].elapsed_ms(plan.mass_properties_ms);
  steps[1].name("planning");
  steps[1].elapsed_ms(plan.planning_ms);
  steps[2].name("verification");
  steps[2].elapsed_ms(plan.verification_ms);
  return steps;
}

void fill_failed_grasp_result(gbc::msg::ResultStatus status, gbc::msg::PipelineStage stage, const std::string& reason,
                              const std::string& message, gbc::msg::GraspResult& out) {
  out.status(status);
  out.failed_stage(stage);
  out.reason(reason);
  out.message(message);
  out.handle_part_id(-1);
  out.contacts({});
}

std::vector<Contact> contacts_from(const gbc::msg::GraspResult& result) {
  std::vector<Contact> contacts;
  for (const gbc::msg::Contact& c : result.contacts()) {
    contacts.emplace_back(Eigen::Vector3d(c.position()[0], c.position()[1], c.position()[2]),
                          Eigen::Vector3d(c.normal()[0], c.normal()[1], c.normal()[2]), c.part_id());
  }
  return contacts;
}

WrenchOptions wrench_options_from(const gbc::msg::ForceClosureCertificate& certificate) {
  WrenchOptions w;
  w.mu = certificate.friction_coefficient();
  w.edges = certificate.cone_edges();
  w.torque_length = certificate.torque_scale();
  return w;
}

ForceClosureCertificate certificate_from(const gbc::msg::ForceClosureCertificate& certificate) {
  ForceClosureCertificate c;
  for (size_t k = 0; k < 6; ++k) c.basis[k] = wrench_id(certificate.basis()[k]);
  c.gamma = wrench_id(certificate.gamma());
  for (int k = 0; k < 6; ++k) c.coefficients(k) = certificate.coefficients()[static_cast<size_t>(k)];
  return c;
}

const char* to_string(gbc::msg::ResultStatus status) {
  switch (status) {
    case gbc::msg::STATUS_OK: return "OK";
    case gbc::msg::STATUS_NO_GRASP: return "NO_GRASP";
    case gbc::msg::STATUS_INVALID_INPUT: return "INVALID_INPUT";
    case gbc::msg::STATUS_TIMEOUT: return "TIMEOUT";
    case gbc::msg::STATUS_INTERNAL_ERROR: return "INTERNAL_ERROR";
  }
  return "UNKNOWN";
}

const char* to_string(gbc::msg::PipelineStage stage) {
  switch (stage) {
    case gbc::msg::STAGE_NONE: return "none";
    case gbc::msg::STAGE_SEGMENT: return "segment";
    case gbc::msg::STAGE_FIT: return "fit";
    case gbc::msg::STAGE_CLASSIFY: return "classify";
    case gbc::msg::STAGE_PLAN: return "plan";
    case gbc::msg::STAGE_TOOL: return "tool";
  }
  return "unknown";
}

}  // namespace gbc::dds
