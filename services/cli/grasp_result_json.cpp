#include "grasp_result_json.h"

#include <cmath>

#include "dds/grasp_result_convert.h"
#include "grasp/contact_wrenches.h"

namespace gbc::cli {

namespace {

nlohmann::json vec(const std::array<double, 3>& v, double scale = 1.0) {
  return nlohmann::json::array({v[0] * scale, v[1] * scale, v[2] * scale});
}

const char* shape_name(gbc::msg::ShapeClass shape) {
  switch (shape) {
    case gbc::msg::SHAPE_CUBOID: return "cuboid";
    case gbc::msg::SHAPE_ELLIPSOID: return "ellipsoid";
    case gbc::msg::SHAPE_CYLINDER: return "cylinder";
    case gbc::msg::SHAPE_TAPERED_CUBOID: return "tapered_cuboid";
    case gbc::msg::SHAPE_TAPERED_CYLINDER: return "tapered_cylinder";
    case gbc::msg::SHAPE_BENT_CUBOID: return "bent_cuboid";
    case gbc::msg::SHAPE_BENT_CYLINDER: return "bent_cylinder";
    case gbc::msg::SHAPE_UNCLASSIFIED: break;
  }
  return "unclassified";
}

nlohmann::json wrench_ref_json(const gbc::msg::WrenchRef& r) {
  return {{"finger", r.finger()}, {"edge", r.edge() < 0 ? nlohmann::json("normal") : nlohmann::json(r.edge())}};
}

double step_ms(const gbc::msg::StageRecord& record, const std::string& name) {
  for (const auto& s : record.steps()) {
    if (s.name() == name) return s.elapsed_ms();
  }
  return 0.0;
}

}  // namespace

std::string status_word(const gbc::msg::GraspResult& r) {
  if (r.status() == gbc::msg::STATUS_INTERNAL_ERROR && r.reason() == "unverified_certificate") return "UNVERIFIED";
  return dds::to_string(r.status());
}

nlohmann::json grasp_result_json(const gbc::msg::GraspResult& r, const GraspJsonContext& context) {
  const double scale = r.unit_scale() > 0 ? r.unit_scale() : 1.0;
  const double out_scale = 1.0 / scale;  // metres -> the request's units
  const gbc::msg::ForceClosureCertificate& c = r.certificate();
  nlohmann::json j;
  j["status"] = status_word(r);
  j["reason"] = r.reason();
  j["why"] = r.message();
  j["request_id"] = r.request_id().to_string();
  j["object_id"] = r.object_id();
  j["failed_stage"] = dds::to_string(r.failed_stage());
  j["file"] = context.file;
  j["units"] = std::fabs(scale - 0.001) < 1e-12 ? "mm" : "m";
  j["mu"] = c.friction_coefficient();
  j["edges"] = c.cone_edges();
  j["torque_length"] = c.torque_scale() * out_scale;
  j["fingers"] = r.finger_count();
  j["seed"] = r.seed();
  j["center_of_mass"] = vec(c.center_of_mass(), out_scale);

  nlohmann::json parts = nlohmann::json::array();
  std::vector<double> scores;
  for (const gbc::msg::PartReport& p : r.parts()) {
    parts.push_back({{"label", p.part_id()},
                     {"shape", shape_name(p.shape())},
                     {"fit_status", p.fit_status()},
                     {"score", p.score()},
                     {"vertices", p.vertex_count()}});
    scores.push_back(p.score());
  }
  j["parts"] = parts;
  const int handle = r.handle_part_id();
  if (handle >= 0 && static_cast<size_t>(handle) < r.parts().size()) {
    const gbc::msg::PartReport& h = r.parts()[static_cast<size_t>(handle)];
    j["handle"] = {{"part", handle},
                   {"score", h.score()},
                   {"scores", scores},
                   {"shape", shape_name(h.shape())},
                   {"model_version", r.model_version()},
                   {"candidates", r.candidate_count()},
                   {"axis", {{"point", vec(r.handle_axis_point(), out_scale)}, {"direction", vec(r.handle_axis_direction())}}}};
  } else {
    j["handle"] = nullptr;
  }

  WrenchOptions w;
  const bool have_wrench_options = c.friction_coefficient() > 0 && c.cone_edges() >= 3;
  if (have_wrench_options) {
    w.mu = c.friction_coefficient();
    w.edges = c.cone_edges();
  }
  nlohmann::json contacts = nlohmann::json::array();
  for (size_t i = 0; i < r.contacts().size(); ++i) {
    const gbc::msg::Contact& k = r.contacts()[i];
    nlohmann::json edges = nlohmann::json::array();
    if (have_wrench_options) {
      const Eigen::Matrix3Xd cone = friction_cone_edges(Eigen::Vector3d(k.normal()[0], k.normal()[1], k.normal()[2]), w);
      for (Eigen::Index e = 0; e < cone.cols(); ++e) edges.push_back({cone(0, e), cone(1, e), cone(2, e)});
    }
    contacts.push_back({{"finger", i},
                        {"position", vec(k.position(), out_scale)},
                        {"normal", vec(k.normal())},
                        {"part", k.part_id()},
                        {"vertex", k.vertex_index() == 0xffffffffu ? nlohmann::json(nullptr)
                                                                   : nlohmann::json(k.vertex_index())},
                        {"cone_edges", edges}});
  }
  j["contacts"] = contacts;
  const bool found = !r.contacts().empty();
  j["quality"] = found ? nlohmann::json(r.quality().ferrari_canny()) : nlohmann::json(nullptr);
  j["basis_quality"] = found ? nlohmann::json(r.quality().basis_quality()) : nlohmann::json(nullptr);
  if (found && c.force_closure()) {
    nlohmann::json basis = nlohmann::json::array();
    for (const auto& b : c.basis()) basis.push_back(wrench_ref_json(b));
    j["certificate"] = {{"basis", basis},
                        {"gamma", wrench_ref_json(c.gamma())},
                        {"coefficients", std::vector<double>(c.coefficients().begin(), c.coefficients().end())},
                        {"verified", c.verified()},
                        {"reason", c.check_reason()},
                        {"hadamard_ratio", c.hadamard_ratio()},
                        {"max_coefficient", c.max_coefficient()},
                        {"residual", c.residual()}};
  } else {
    j["certificate"] = nullptr;
  }
  if (!r.hand().name().empty()) {
    const gbc::msg::HandPlacement& h = r.hand();
    j["hand"] = {{"name", h.name()},
                 {"placements_tried", h.placements_tried()},
                 {"placements_planned", h.placements_planned()},
                 {"palm_origin", vec(h.palm_origin(), out_scale)},
                 {"palm_approach", vec(h.palm_approach())},
                 {"palm_x", vec(h.palm_x())}};
  } else {
    j["hand"] = nullptr;
  }
  const gbc::msg::SearchReport& s = r.search();
  j["search"] = {{"first_draws", s.first_draws()},
                 {"rejected_geometry", s.rejected_geometry()},
                 {"rejected_threshold", s.rejected_threshold()},
                 {"nth_tests", s.nth_tests()},
                 {"grasps_found", s.grasps_found()},
                 {"elapsed_ms", s.elapsed_ms()}};
  const gbc::msg::PipelineTrace& t = r.trace();
  j["trace"] = {{"segment", t.segment().instance().to_string()},
                {"fit", t.fit().instance().to_string()},
                {"classify", t.classify().instance().to_string()},
                {"plan", t.plan().instance().to_string()}};
  j["timings_ms"] = {{"load", context.load_ms},
                     {"mass_properties", step_ms(t.plan(), "mass_properties")},
                     {"segmentation", t.segment().elapsed_ms()},
                     {"fitting", t.fit().elapsed_ms()},
                     {"classification", t.classify().elapsed_ms()},
                     {"planning", step_ms(t.plan(), "planning")},
                     {"verification", step_ms(t.plan(), "verification")},
                     {"total", t.total_ms()}};
  return j;
}

}  // namespace gbc::cli
