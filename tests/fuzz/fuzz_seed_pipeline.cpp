#include "fuzz_seed_pipeline.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "classify/handle_classifier.h"
#include "classifier/classify_request.h"
#include "dds/participant.h"
#include "dds/recording.h"
#include "fitter/fit_request.h"
#include "planner/plan_request.h"
#include "segmenter/segment_request.h"
#include "shapes/synthetic_object.h"

namespace gbc::fuzz {
namespace {

[[noreturn]] void seed_failed(const char* stage, gbc::msg::ResultStatus status, const std::string& message) {
  std::fprintf(stderr, "gbc fuzz seed pipeline: %s answered status %d: %s\n", stage, static_cast<int>(status),
               message.c_str());
  std::abort();
}

// A coarse "mug": a rounded box body and a thick bar handle, 204 vertices (the named
// objects' thin parts force a fine grid: thousands of vertices, too slow a seed to fuzz).
SyntheticObject make_seed_object() {
  SuperquadricParameters body;
  body.size = {0.03, 0.03, 0.045};
  body.e1 = 0.4;
  body.e2 = 0.4;
  SuperquadricParameters handle;
  handle.size = {0.014, 0.014, 0.045};
  handle.e1 = 0.2;
  handle.e2 = 1.0;
  handle.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  handle.translation = {0.065, 0.0, 0.0};
  SyntheticObjectOptions options;
  options.cell_size = 0.02;  // 204 vertices, 2 parts; the planner certifies a 4-finger grasp on the handle
  return make_superquadric_assembly("mug", {Superquadric(body), Superquadric(handle)}, {"body", "handle"}, options);
}

SeedPipeline make_seed_pipeline() {
  const StageConfig& config = fuzz_stage_config();
  SeedPipeline s;
  const SyntheticObject mug = make_seed_object();
  std::vector<float> vertices;
  for (Eigen::Index i = 0; i < mug.mesh.vertices().rows(); ++i) {
    for (int k = 0; k < 3; ++k) vertices.push_back(static_cast<float>(mug.mesh.vertices()(i, k)));
  }
  std::vector<std::uint32_t> triangles;
  for (Eigen::Index f = 0; f < mug.mesh.faces().rows(); ++f) {
    for (int k = 0; k < 3; ++k) triangles.push_back(static_cast<std::uint32_t>(mug.mesh.faces()(f, k)));
  }
  s.request.request_id("6f1c2a9e-3b7d-4c52-9a0e-1d2f3b4c5d6e");
  s.request.object_id("mug");
  s.request.stamp_ns(1734100000123456789LL);
  s.request.source_name("mug.ply");
  s.request.units(gbc::msg::UNIT_METRE);
  s.request.timeout_ms(30000);
  s.request.vertices(std::move(vertices));
  s.request.triangles(std::move(triangles));

  services::segment_request(s.request, config.segmenter, MeshLoadOptions{}, s.segmented);
  if (s.segmented.status() != gbc::msg::STATUS_OK) seed_failed("segment_request", s.segmented.status(), s.segmented.message());
  services::fit_request(s.segmented, config.fitter, PartModelOptions{}, s.models);
  if (s.models.status() != gbc::msg::STATUS_OK) seed_failed("fit_request", s.models.status(), s.models.message());
  const HandleClassifier classifier = HandleClassifier::load(GBC_DEFAULT_HANDLE_MODEL);
  services::classify_request(s.models, classifier, s.choice);
  if (s.choice.status() != gbc::msg::STATUS_OK) seed_failed("classify_request", s.choice.status(), s.choice.message());
  services::plan_request(s.segmented, s.choice, config.planner, s.result);
  if (s.result.status() != gbc::msg::STATUS_OK) seed_failed("plan_request", s.result.status(), s.result.message());

  s.status.instance("fitter-4711@robot-pc");
  s.status.stage(gbc::msg::STAGE_FIT);
  s.status.sequence_number(12);
  s.status.stamp_ns(1734100001000000000LL);
  s.status.heartbeat_period_ms(500);
  s.status.accepting(true);
  s.status.processed(7);
  s.status.failed(1);
  s.status.in_flight(1);
  s.status.working_on({gbc::msg::RequestId(s.request.request_id())});
  s.status.finished({gbc::msg::RequestId("0b8f7d1a-3c4e-4f5a-8b9c-0d1e2f3a4b5c")});
  s.status.pending(2);
  s.status.last_error("fitter: SegmentedMesh x holds 4 coordinates");
  s.status.last_error_stamp_ns(1734100000500000000LL);
  s.status.uptime_s(12.5);
  s.status.host("robot-pc");
  s.status.pid(4711);
  s.status.version("0.1.0");
  return s;
}

}  // namespace

const StageConfig& fuzz_stage_config() {
  static const StageConfig config = [] {
    StageConfig c;
    c.planner.options.planner.time_budget_ms = 100.0;
    return c;
  }();
  return config;
}

const SeedPipeline& seed_pipeline() {
  static const SeedPipeline pipeline = make_seed_pipeline();
  return pipeline;
}

std::vector<std::uint8_t> serialize_payload(gbc::dds::Topic topic, const void* sample) {
  // serialize_sample takes a non-const pointer (TypeSupport's signature); it does not write it.
  return gbc::dds::serialize_sample(gbc::dds::topic_type_support(topic), const_cast<void*>(sample));
}

}  // namespace gbc::fuzz
