// Round trips of every gbc message type through its fastddsgen-generated serializer, and the
// properties of the generated types the services rely on (unbounded sizes, keys, bad bytes).
#include "idl_samples.h"

#include "gbc/GraspResultPubSubTypes.h"
#include "gbc/HandleChoicePubSubTypes.h"
#include "gbc/MeshRequestPubSubTypes.h"
#include "gbc/PartModelsPubSubTypes.h"
#include "gbc/SegmentedMeshPubSubTypes.h"
#include "gbc/ServiceStatusPubSubTypes.h"

#include <fastrtps/rtps/common/InstanceHandle.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using gbc_test::serialize_sample;

namespace {

template <class PubSubType, class T>
T round_trip(T& sample, uint32_t* serialized_length = nullptr) {
  PubSubType type;
  SerializedPayload_t payload;
  EXPECT_TRUE(serialize_sample(type, sample, payload));
  EXPECT_LE(payload.length, type.getSerializedSizeProvider(&sample)());
  if (serialized_length != nullptr) *serialized_length = payload.length;
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

template <class Vec>
void expect_same_bytes(const Vec& a, const Vec& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  if (!a.empty()) {
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0]))) << what;
  }
}

}  // namespace

TEST(MeshRequest, RoundTrips200kVertices) {
  gbc::msg::MeshRequest in = gbc_test::make_mesh_request();
  ASSERT_EQ(in.vertices().size(), 3u * 200000u);
  ASSERT_EQ(in.triangles().size(), 3u * 400000u);

  uint32_t length = 0;
  const gbc::msg::MeshRequest out = round_trip<gbc::msg::MeshRequestPubSubType>(in, &length);
  // 4 encapsulation + 600k floats x 4 bytes + 1.2M indices x 4 bytes + small fields.
  EXPECT_GT(length, (600000u + 1200000u) * 4u);
  EXPECT_LT(length, (600000u + 1200000u) * 4u + 512u);

  EXPECT_TRUE(out == in);
  EXPECT_EQ(out.request_id(), in.request_id());
  EXPECT_EQ(out.object_id(), in.object_id());
  EXPECT_EQ(out.stamp_ns(), in.stamp_ns());
  EXPECT_EQ(out.source_name(), in.source_name());
  EXPECT_EQ(out.units(), gbc::msg::UNIT_MILLIMETRE);
  EXPECT_EQ(out.timeout_ms(), 30000u);
  expect_same_bytes(out.vertices(), in.vertices(), "vertices");
  expect_same_bytes(out.triangles(), in.triangles(), "triangles");
  for (size_t i = 0; i < in.vertices().size(); ++i) {
    ASSERT_EQ(out.vertices()[i], in.vertices()[i]) << "vertex coordinate " << i;
  }
  for (size_t i = 0; i < in.triangles().size(); ++i) {
    ASSERT_EQ(out.triangles()[i], in.triangles()[i]) << "triangle index " << i;
  }
  EXPECT_EQ(out.options().finger_count(), 4u);
  EXPECT_EQ(out.options().friction_coefficient(), 0.5);
  EXPECT_EQ(out.options().cone_edges(), 3u);
  EXPECT_EQ(out.options().segmentation(), gbc::msg::SEGMENTATION_WATERSHED);
  EXPECT_EQ(out.options().seed(), 0x9e3779b97f4a7c15ULL);
  EXPECT_EQ(out.options().max_attempts(), 200u);
  EXPECT_TRUE(out.options().use_hand_model());
}

// fastddsgen 2.3 counts 100 elements per unbounded sequence in getMaxCdrSerializedSize(), so
// the type's fixed size (m_typeSize) is useless for a mesh: a payload of that size cannot hold
// it, and only getSerializedSizeProvider() gives the real size. The generated serializer must
// report the overflow (false) rather than crash, and the type must say it is unbounded so that
// Fast DDS neither preallocates m_typeSize-sized payloads for data sharing nor trusts it.
TEST(MeshRequest, UnboundedTypeIsSizedPerSample) {
  gbc::msg::MeshRequestPubSubType type;
  gbc::msg::MeshRequest mesh = gbc_test::make_mesh_request();
  const uint32_t real = type.getSerializedSizeProvider(&mesh)();
  EXPECT_LT(type.m_typeSize, real / 100);
  EXPECT_FALSE(type.is_bounded());
  EXPECT_FALSE(type.is_plain());

  SerializedPayload_t small(type.m_typeSize);
  EXPECT_FALSE(type.serialize(&mesh, &small));

  SerializedPayload_t exact(real);
  EXPECT_TRUE(type.serialize(&mesh, &exact));
  EXPECT_LE(exact.length, real);
}

TEST(MeshRequest, EmptyRequestRoundTrips) {
  gbc::msg::MeshRequest in;  // zero-initialised: every field at its documented default
  EXPECT_EQ(in.units(), gbc::msg::UNIT_AUTO);
  EXPECT_EQ(in.options().segmentation(), gbc::msg::SEGMENTATION_DEFAULT);
  EXPECT_TRUE(round_trip<gbc::msg::MeshRequestPubSubType>(in) == in);
}

TEST(SegmentedMesh, RoundTrips) {
  gbc::msg::SegmentedMesh in = gbc_test::make_segmented_mesh();
  const gbc::msg::SegmentedMesh out = round_trip<gbc::msg::SegmentedMeshPubSubType>(in);
  EXPECT_TRUE(out == in);
  expect_same_bytes(out.vertices(), in.vertices(), "vertices");
  expect_same_bytes(out.part_labels(), in.part_labels(), "part_labels");
  ASSERT_EQ(out.parts().size(), 3u);
  EXPECT_EQ(out.parts()[2].face_count(), 1602u);
  ASSERT_EQ(out.adjacency().size(), 2u);
  EXPECT_EQ(out.adjacency()[1].boundary_length(), 0.094);
  EXPECT_EQ(out.center_of_mass()[2], 0.03);
  EXPECT_EQ(out.trace().segment().instance(), "segmenter-1@hostA");
  ASSERT_EQ(out.trace().segment().steps().size(), 2u);
  EXPECT_EQ(out.trace().segment().steps()[1].name(), "region_growing");
}

TEST(PartModels, RoundTrips) {
  gbc::msg::PartModels in = gbc_test::make_part_models();
  const gbc::msg::PartModels out = round_trip<gbc::msg::PartModelsPubSubType>(in);
  EXPECT_TRUE(out == in);
  ASSERT_EQ(out.parts().size(), 3u);
  const gbc::msg::SuperquadricParameters& p = out.parts()[1].parameters();
  const double fifteen[15] = {p.a1(), p.a2(), p.a3(), p.e1(), p.e2(), p.kx(), p.ky(), p.k(),
                              p.alpha(), p.px(), p.py(), p.pz(), p.phi(), p.theta(), p.psi()};
  const double expected[15] = {0.02, 0.024, 0.1, 0.1, 1.0, -0.2, 0.3, 4.0, 0.7, 0.002, -0.02, 0.03, 0.1, 1.2, -2.9};
  for (int i = 0; i < 15; ++i) EXPECT_DOUBLE_EQ(fifteen[i], expected[i]) << "parameter " << i;
  EXPECT_EQ(out.parts()[1].shape(), gbc::msg::SHAPE_BENT_CYLINDER);
  EXPECT_FALSE(out.parts()[2].converged());
  EXPECT_EQ(out.trace().fit().instance(), "fitter-3@hostB");
}

TEST(HandleChoice, RoundTrips) {
  gbc::msg::HandleChoice in = gbc_test::make_handle_choice();
  const gbc::msg::HandleChoice out = round_trip<gbc::msg::HandleChoicePubSubType>(in);
  EXPECT_TRUE(out == in);
  EXPECT_EQ(out.handle_part_id(), 1u);
  ASSERT_EQ(out.scores().size(), 3u);
  EXPECT_EQ(out.scores()[1].score(), 0.93);
  EXPECT_EQ(out.model_version(), "mlp-16-5-1 sha256:9f2c41d0");
  EXPECT_EQ(out.parts().size(), 3u);
}

TEST(GraspResult, RoundTrips) {
  gbc::msg::GraspResult in = gbc_test::make_grasp_result();
  const gbc::msg::GraspResult out = round_trip<gbc::msg::GraspResultPubSubType>(in);
  EXPECT_TRUE(out == in);
  EXPECT_EQ(out.status(), gbc::msg::STATUS_OK);
  ASSERT_EQ(out.contacts().size(), 4u);
  EXPECT_EQ(out.contacts()[3].vertex_index(), 1051u);
  EXPECT_EQ(out.contacts()[2].normal()[0], std::cos(3.0));
  EXPECT_EQ(out.quality().ferrari_canny(), 0.0456);
  EXPECT_EQ(out.certificate().basis()[5].finger(), 2u);
  EXPECT_EQ(out.certificate().basis()[5].edge(), 2);
  EXPECT_EQ(out.certificate().gamma().edge(), -1);
  EXPECT_EQ(out.certificate().coefficients()[4], -2.0);
  EXPECT_EQ(out.trace().plan().instance(), "planner-2@hostC");
  EXPECT_EQ(out.trace().total_ms(), 1290.0);

  gbc::msg::GraspResult failed;
  failed.request_id("r-2");
  failed.status(gbc::msg::STATUS_INVALID_INPUT);
  failed.failed_stage(gbc::msg::STAGE_SEGMENT);
  failed.message("mesh.off: vertex 12 has a NaN coordinate");
  const gbc::msg::GraspResult failed_out = round_trip<gbc::msg::GraspResultPubSubType>(failed);
  EXPECT_TRUE(failed_out == failed);
  EXPECT_EQ(failed_out.failed_stage(), gbc::msg::STAGE_SEGMENT);
}

TEST(ServiceStatus, RoundTrips) {
  gbc::msg::ServiceStatus in = gbc_test::make_service_status();
  const gbc::msg::ServiceStatus out = round_trip<gbc::msg::ServiceStatusPubSubType>(in);
  EXPECT_TRUE(out == in);
  EXPECT_EQ(out.instance(), "fitter-3@hostB");
  EXPECT_EQ(out.stage(), gbc::msg::STAGE_FIT);
  EXPECT_EQ(out.processed(), 9876u);
}

// request_id is every pipeline topic's key; the instance handle depends on it alone.
TEST(Keys, RequestIdIsTheInstance) {
  gbc::msg::GraspResultPubSubType type;
  ASSERT_TRUE(type.m_isGetKeyDefined);
  gbc::msg::GraspResult a = gbc_test::make_grasp_result();
  gbc::msg::GraspResult b;  // same id, different everything else
  b.request_id(a.request_id());
  b.status(gbc::msg::STATUS_TIMEOUT);
  gbc::msg::GraspResult c = a;
  c.request_id("another-request");
  InstanceHandle_t ha, hb, hc;
  ASSERT_TRUE(type.getKey(&a, &ha));
  ASSERT_TRUE(type.getKey(&b, &hb));
  ASSERT_TRUE(type.getKey(&c, &hc));
  EXPECT_EQ(ha, hb);
  EXPECT_NE(ha, hc);

  gbc::msg::MeshRequestPubSubType mesh_type;
  gbc::msg::SegmentedMeshPubSubType seg_type;
  gbc::msg::PartModelsPubSubType parts_type;
  gbc::msg::HandleChoicePubSubType handle_type;
  EXPECT_TRUE(mesh_type.m_isGetKeyDefined);
  EXPECT_TRUE(seg_type.m_isGetKeyDefined);
  EXPECT_TRUE(parts_type.m_isGetKeyDefined);
  EXPECT_TRUE(handle_type.m_isGetKeyDefined);
  // Same request id -> same instance handle on every topic (the planner's join key).
  gbc::msg::MeshRequest m;
  m.request_id(a.request_id());
  InstanceHandle_t hm;
  ASSERT_TRUE(mesh_type.getKey(&m, &hm));
  EXPECT_EQ(hm, ha);
}

TEST(Keys, ServiceStatusIsKeyedOnInstance) {
  gbc::msg::ServiceStatusPubSubType type;
  ASSERT_TRUE(type.m_isGetKeyDefined);
  gbc::msg::ServiceStatus a = gbc_test::make_service_status();
  gbc::msg::ServiceStatus b = a;
  b.sequence_number(a.sequence_number() + 1);
  b.in_flight(0);
  gbc::msg::ServiceStatus c = a;
  c.instance("fitter-4@hostB");
  InstanceHandle_t ha, hb, hc;
  ASSERT_TRUE(type.getKey(&a, &ha));
  ASSERT_TRUE(type.getKey(&b, &hb));
  ASSERT_TRUE(type.getKey(&c, &hc));
  EXPECT_EQ(ha, hb);
  EXPECT_NE(ha, hc);
}

// The key is a bounded string: an over-long id is truncated to 64 characters on assignment,
// so computing the key can never overflow the key buffer (it would throw with an unbounded
// string longer than 255 characters).
TEST(Keys, OverlongRequestIdIsTruncatedNotFatal) {
  gbc::msg::MeshRequestPubSubType type;
  gbc::msg::MeshRequest m;
  m.request_id(std::string(1000, 'x'));
  EXPECT_EQ(m.request_id().size(), 64u);
  InstanceHandle_t h;
  EXPECT_NO_THROW(EXPECT_TRUE(type.getKey(&m, &h)));
  const gbc::msg::MeshRequest out = round_trip<gbc::msg::MeshRequestPubSubType>(m);
  EXPECT_EQ(out.request_id(), std::string(64, 'x'));
}

// Bytes from the network must never crash a reader: a truncated payload and a sequence length
// that the payload cannot hold both make deserialize() return false.
TEST(Deserialize, RefusesTruncatedAndInconsistentPayloads) {
  gbc::msg::GraspResultPubSubType type;
  gbc::msg::GraspResult in = gbc_test::make_grasp_result();
  SerializedPayload_t payload;
  ASSERT_TRUE(serialize_sample(type, in, payload));
  const uint32_t full = payload.length;
  for (uint32_t len : {0u, 4u, 8u, full / 3, full / 2, full - 1}) {
    payload.length = len;
    gbc::msg::GraspResult out;
    EXPECT_FALSE(type.deserialize(&payload, &out)) << "length " << len << " of " << full;
  }

  gbc::msg::MeshRequestPubSubType mesh_type;
  gbc::msg::MeshRequest small = gbc_test::make_mesh_request(8, 6);
  SerializedPayload_t mesh_payload;
  ASSERT_TRUE(serialize_sample(mesh_type, small, mesh_payload));
  // Find the vertices' length field (144 floats) and claim 2^31 elements instead.
  const uint32_t count = 3u * 8u * 6u;
  uint8_t* found = nullptr;
  for (uint32_t i = 4; i + 4 <= mesh_payload.length; i += 4) {
    uint32_t v;
    std::memcpy(&v, mesh_payload.data + i, 4);
    if (v == count) { found = mesh_payload.data + i; break; }
  }
  ASSERT_NE(found, nullptr);
  const uint32_t huge = 0x80000000u;
  std::memcpy(found, &huge, 4);
  gbc::msg::MeshRequest out;
  EXPECT_FALSE(mesh_type.deserialize(&mesh_payload, &out));
}
