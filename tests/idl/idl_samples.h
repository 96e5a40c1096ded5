// Sample factories shared by the IDL round-trip test and the serialization benchmark:
// one non-trivial sample of every gbc message type, and large meshes.
#pragma once

#include "gbc/GraspResult.h"
#include "gbc/HandleChoice.h"
#include "gbc/MeshRequest.h"
#include "gbc/PartModels.h"
#include "gbc/SegmentedMesh.h"
#include "gbc/ServiceStatus.h"

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace gbc_test {

/// A closed torus of rings x segments vertices and 2 x rings x segments triangles, flat layout.
struct FlatMesh {
  std::vector<float> vertices;
  std::vector<uint32_t> triangles;
  std::vector<float> normals;
};

inline FlatMesh make_torus(uint32_t rings, uint32_t segments, float major = 0.08f, float minor = 0.02f) {
  FlatMesh m;
  const double two_pi = 6.283185307179586;
  m.vertices.reserve(3u * rings * segments);
  m.normals.reserve(3u * rings * segments);
  for (uint32_t i = 0; i < rings; ++i) {
    const double u = two_pi * i / rings;
    for (uint32_t j = 0; j < segments; ++j) {
      const double v = two_pi * j / segments;
      const double nx = std::cos(u) * std::cos(v), ny = std::sin(u) * std::cos(v), nz = std::sin(v);
      const double r = major + minor * std::cos(v);
      m.vertices.push_back(static_cast<float>(r * std::cos(u)));
      m.vertices.push_back(static_cast<float>(r * std::sin(u)));
      m.vertices.push_back(static_cast<float>(minor * std::sin(v)));
      m.normals.push_back(static_cast<float>(nx));
      m.normals.push_back(static_cast<float>(ny));
      m.normals.push_back(static_cast<float>(nz));
    }
  }
  m.triangles.reserve(6u * rings * segments);
  for (uint32_t i = 0; i < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = i * segments + j, b = ((i + 1) % rings) * segments + j;
      const uint32_t c = ((i + 1) % rings) * segments + (j + 1) % segments, d = i * segments + (j + 1) % segments;
      m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
    }
  }
  return m;
}

/// 500 x 400 torus: 200,000 vertices, 400,000 triangles.
inline gbc::msg::MeshRequest make_mesh_request(uint32_t rings = 500, uint32_t segments = 400) {
  FlatMesh m = make_torus(rings, segments);
  gbc::msg::MeshRequest r;
  r.request_id("6f1c2a9e-3b7d-4c52-9a0e-1d2f3b4c5d6e");
  r.object_id("torus-200k");
  r.stamp_ns(1734100000123456789LL);
  r.source_name("/data/objects/torus-200k.ply");
  r.units(gbc::msg::UNIT_MILLIMETRE);
  r.timeout_ms(30000);
  r.vertices(std::move(m.vertices));
  r.triangles(std::move(m.triangles));
  gbc::msg::GraspOptions o;
  o.finger_count(4);
  o.friction_coefficient(0.5);
  o.cone_edges(3);
  o.segmentation(gbc::msg::SEGMENTATION_WATERSHED);
  o.seed(0x9e3779b97f4a7c15ULL);
  o.max_attempts(200);
  o.use_hand_model(true);
  r.options(o);
  return r;
}

inline gbc::msg::StageRecord make_stage_record(const std::string& instance, int64_t started_ns, double ms) {
  gbc::msg::StageRecord s;
  s.instance(instance);
  s.started_ns(started_ns);
  s.elapsed_ms(ms);
  gbc::msg::StepTiming a;
  a.name("curvature");
  a.elapsed_ms(ms * 0.25);
  gbc::msg::StepTiming b;
  b.name("region_growing");
  b.elapsed_ms(ms * 0.75);
  s.steps({a, b});
  return s;
}

inline gbc::msg::PipelineTrace make_trace() {
  gbc::msg::PipelineTrace t;
  t.segment(make_stage_record("segmenter-1@hostA", 1734100000200000000LL, 812.5));
  t.fit(make_stage_record("fitter-3@hostB", 1734100001100000000LL, 95.25));
  t.classify(make_stage_record("classifier-1@hostA", 1734100001300000000LL, 1.5));
  t.plan(make_stage_record("planner-2@hostC", 1734100001400000000LL, 3.75));
  t.total_ms(1290.0);
  return t;
}

inline gbc::msg::SuperquadricParameters make_superquadric(double s) {
  gbc::msg::SuperquadricParameters p;
  p.a1(0.01 * s); p.a2(0.012 * s); p.a3(0.05 * s);
  p.e1(0.1); p.e2(1.0); p.kx(-0.2); p.ky(0.3); p.k(4.0); p.alpha(0.7);
  p.px(0.001 * s); p.py(-0.02); p.pz(0.03); p.phi(0.1); p.theta(1.2); p.psi(-2.9);
  return p;
}

inline gbc::msg::PartModel make_part_model(uint16_t id) {
  gbc::msg::PartModel m;
  m.part_id(id);
  m.parameters(make_superquadric(1.0 + id));
  m.shape(id % 2 ? gbc::msg::SHAPE_BENT_CYLINDER : gbc::msg::SHAPE_TAPERED_CUBOID);
  m.residual(0.0125 * (id + 1));
  m.converged(id != 2);
  m.iterations(37u + id);
  m.point_count(1200u * (id + 1));
  return m;
}

inline gbc::msg::SegmentedMesh make_segmented_mesh(uint32_t rings = 60, uint32_t segments = 40) {
  FlatMesh m = make_torus(rings, segments);
  gbc::msg::SegmentedMesh s;
  s.request_id("0b8f7d1a-3c4e-4f5a-8b9c-0d1e2f3a4b5c");
  s.object_id("mug");
  s.stamp_ns(1734100000123456789LL);
  s.status(gbc::msg::STATUS_OK);
  s.message("3 parts");
  const size_t nv = m.vertices.size() / 3;
  std::vector<uint16_t> labels(nv);
  for (size_t i = 0; i < nv; ++i) labels[i] = static_cast<uint16_t>(i * 3 / nv);
  s.vertices(std::move(m.vertices));
  s.triangles(std::move(m.triangles));
  s.normals(std::move(m.normals));
  s.unit_scale(0.001);
  s.source_vertex_count(static_cast<uint32_t>(nv + 17));
  s.source_face_count(static_cast<uint32_t>(2 * nv + 3));
  s.center_of_mass({0.001, -0.002, 0.03});
  s.surface_area(0.0631);
  s.volume(6.3e-4);
  s.method(gbc::msg::SEGMENTATION_WATERSHED);
  s.part_labels(std::move(labels));
  std::vector<gbc::msg::PartSummary> parts;
  for (uint16_t p = 0; p < 3; ++p) {
    gbc::msg::PartSummary ps;
    ps.part_id(p);
    ps.vertex_count(800u + p);
    ps.face_count(1600u + p);
    ps.area(0.02 + 0.001 * p);
    parts.push_back(ps);
  }
  s.parts(parts);
  gbc::msg::PartAdjacency a01, a12;
  a01.part_a(0); a01.part_b(1); a01.boundary_length(0.126);
  a12.part_a(1); a12.part_b(2); a12.boundary_length(0.094);
  s.adjacency({a01, a12});
  gbc::msg::PipelineTrace t = make_trace();
  t.fit(gbc::msg::StageRecord());
  t.classify(gbc::msg::StageRecord());
  t.plan(gbc::msg::StageRecord());
  t.total_ms(0.0);
  s.trace(t);
  return s;
}

inline gbc::msg::PartModels make_part_models() {
  gbc::msg::PartModels p;
  p.request_id("0b8f7d1a-3c4e-4f5a-8b9c-0d1e2f3a4b5c");
  p.object_id("mug");
  p.stamp_ns(1734100000123456789LL);
  p.status(gbc::msg::STATUS_OK);
  p.message("");
  p.object_max_size(0.105);
  p.parts({make_part_model(0), make_part_model(1), make_part_model(2)});
  p.trace(make_trace());
  return p;
}

inline gbc::msg::HandleChoice make_handle_choice() {
  gbc::msg::HandleChoice h;
  h.request_id("0b8f7d1a-3c4e-4f5a-8b9c-0d1e2f3a4b5c");
  h.object_id("mug");
  h.stamp_ns(1734100000123456789LL);
  h.status(gbc::msg::STATUS_OK);
  h.message("handle is part 1 (2 wins of 2)");
  h.handle_part_id(1);
  std::vector<gbc::msg::PartScore> scores;
  for (uint16_t i = 0; i < 3; ++i) {
    gbc::msg::PartScore s;
    s.part_id(i);
    s.score(i == 1 ? 0.93 : 0.11 * (i + 1));
    s.wins(i == 1 ? 2u : i);
    scores.push_back(s);
  }
  h.scores(scores);
  h.model_version("mlp-16-5-1 sha256:9f2c41d0");
  h.parts({make_part_model(0), make_part_model(1), make_part_model(2)});
  h.trace(make_trace());
  return h;
}

inline gbc::msg::GraspResult make_grasp_result() {
  gbc::msg::GraspResult g;
  g.request_id("0b8f7d1a-3c4e-4f5a-8b9c-0d1e2f3a4b5c");
  g.object_id("mug");
  g.stamp_ns(1734100000123456789LL);
  g.status(gbc::msg::STATUS_OK);
  g.failed_stage(gbc::msg::STAGE_NONE);
  g.message("4-finger force-closure grasp on part 1 (handle), quality 0.0123");
  g.handle_part_id(1);
  std::vector<gbc::msg::Contact> contacts;
  for (uint32_t i = 0; i < 4; ++i) {
    gbc::msg::Contact c;
    c.position({0.01 * i, -0.02 + 0.003 * i, 0.05});
    c.normal({std::cos(1.5 * i), std::sin(1.5 * i), 0.0});
    c.part_id(1);
    c.vertex_index(1000u + 17u * i);
    contacts.push_back(c);
  }
  g.contacts(contacts);
  gbc::msg::GraspQuality q;
  q.basis_quality(0.0123);
  q.ferrari_canny(0.0456);
  g.quality(q);
  gbc::msg::ForceClosureCertificate fc;
  fc.force_closure(true);
  fc.friction_coefficient(0.5);
  fc.cone_edges(3);
  fc.center_of_mass({0.001, -0.002, 0.03});
  fc.torque_scale(0.06);
  std::array<gbc::msg::WrenchRef, 6> basis;
  for (size_t k = 0; k < 6; ++k) {
    basis[k].finger(static_cast<uint16_t>(k / 2));
    basis[k].edge(static_cast<int16_t>(k % 3));
  }
  fc.basis(basis);
  gbc::msg::WrenchRef gamma;
  gamma.finger(3);
  gamma.edge(-1);
  fc.gamma(gamma);
  fc.verified(true);
  fc.hadamard_ratio(0.031);
  fc.coefficients({-0.5, -0.25, -1.0, -0.125, -2.0, -0.0625});
  g.certificate(fc);
  g.unit_scale(0.001);
  g.seed(42);
  g.finger_count(4);
  g.reason("none");
  g.trace(make_trace());
  return g;
}

inline gbc::msg::ServiceStatus make_service_status() {
  gbc::msg::ServiceStatus s;
  s.instance("fitter-3@hostB");
  s.stage(gbc::msg::STAGE_FIT);
  s.sequence_number(1234567);
  s.stamp_ns(1734100009000000000LL);
  s.heartbeat_period_ms(500);
  s.accepting(true);
  s.processed(9876);
  s.failed(12);
  s.in_flight(3);
  s.last_error("request 1d2e...: fit did not converge after 5 restarts");
  s.last_error_stamp_ns(1734100008000000000LL);
  s.uptime_s(3600.25);
  s.host("hostB");
  s.pid(4242);
  s.version("0.1.0");
  return s;
}

/// Serializes `sample` with its generated PubSubType into a payload sized by
/// getSerializedSizeProvider (the way Fast DDS sizes payloads of unbounded types).
template <class PubSubType, class T>
bool serialize_sample(PubSubType& type, T& sample, eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  const uint32_t size = type.getSerializedSizeProvider(&sample)();
  if (payload.max_size < size) payload.reserve(size);
  return type.serialize(&sample, &payload);
}

}  // namespace gbc_test
