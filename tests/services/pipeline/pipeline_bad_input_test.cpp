// Bad input over the wire: MeshRequest samples built here (an empty mesh, NaN vertices, three
// vertices and no triangle, arrays that are not triples) each end in exactly one GraspResult with
// STATUS_INVALID_INPUT, the intake's cause as its reason and the intake's sentence as its message
// (the same sentence gbc's intake gives for those arrays in this process), within a deadline; and
// the next good request (the mug) is served OK. Three vertices are refused with or without their
// triangle: the intake needs the 4 triangles of the smallest closed surface.
//
// DDS domain 61 (tests/CMakeLists.txt); the only test of this executable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mesh/intake_mesh.h"
#include "mesh/mesh_intake_error.h"
#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

// How long an INVALID_INPUT may take from the write to its GraspResult. The issue asks for "within
// a second"; measured on the 2-core test machines: see the report printed by the test.
constexpr auto kInvalidInputDeadline = 1000ms;

struct BadCase {
  std::string name;
  std::vector<float> vertices;
  std::vector<std::uint32_t> triangles;
};

gbc::msg::MeshRequest request_of(const BadCase& c) {
  gbc::msg::MeshRequest r;
  r.object_id(c.name);
  r.source_name(c.name);
  r.units(gbc::msg::UNIT_METRE);
  r.timeout_ms(30000);
  r.vertices(c.vertices);
  r.triangles(c.triangles);
  return r;
}

// What gbc's intake says about the request's arrays, in this process: {cause, sentence}, or
// nothing when it accepts them.
std::optional<std::pair<std::string, std::string>> intake_refusal(const gbc::msg::MeshRequest& r) {
  try {
    gbc::intake_mesh(gbc::dds::raw_mesh_from_request(r), gbc::MeshLoadOptions{});
  } catch (const gbc::MeshIntakeError& e) {
    return std::make_pair(std::string(gbc::to_string(e.code())), std::string(e.what()));
  }
  return std::nullopt;
}

}  // namespace

TEST(ServicesPipeline, BadInputOverTheWireIsRefusedAndTheNextRequestServed) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("bad_input_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  const path mug = dir / "mug.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate mug --out '" + mug.string() + "'", dir / "out.txt", dir / "err.txt"), 0)
      << gbc_test::read_text(dir / "err.txt");

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "bad_input");
  for (const char* stage : {"segmenter", "fitter", "classifier", "planner"}) pipeline.start(stage, std::string(stage) + "-1");
  gbc_test::ResultCollector results(pipeline.participant());
  gbc_test::RequestSender sender(pipeline.participant());
  ASSERT_TRUE(pipeline.wait_accepting({"segmenter-1", "fitter-1", "classifier-1", "planner-1"}));
  ASSERT_TRUE(sender.wait_matched(1, 30s)) << "the segmenter's MeshRequest reader did not match";
  ASSERT_TRUE(results.wait_matched(1, 30s)) << "the planner's GraspResult writer did not match";

  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A tetrahedron, then the same with one NaN coordinate.
  const std::vector<float> tetra = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0, 0, 0, 0.1f};
  const std::vector<std::uint32_t> tetra_faces = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::vector<float> tetra_nan = tetra;
  tetra_nan[7] = nan;
  const std::vector<BadCase> cases = {
      {"empty-mesh", {}, {}},
      {"nan-vertices", tetra_nan, tetra_faces},
      {"three-vertices", {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0}, {}},
      {"lone-triangle", {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0}, {0, 1, 2}},
      {"not-triples", {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0, 1}, {0, 1, 2}},
  };
  std::vector<double> latencies_ms;
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    gbc::msg::MeshRequest request = request_of(c);
    gbc_test::restamp(request, c.name);
    const std::string id = request.request_id().to_string();
    const auto expected = intake_refusal(request);
    ASSERT_TRUE(expected.has_value()) << "the intake accepts the '" << c.name << "' arrays in process";
    const auto sent = Clock::now();
    ASSERT_TRUE(sender.send(request));
    ASSERT_TRUE(results.wait_for({id}, 30s)) << "no GraspResult for " << id << " in 30 s";
    const auto got = results.first(id);
    const double ms = std::chrono::duration<double, std::milli>(got->at - sent).count();
    latencies_ms.push_back(ms);
    std::cerr << c.name << ": INVALID_INPUT after " << ms << " ms: " << got->result.message() << "\n";
    const double deadline_ms = std::chrono::duration<double, std::milli>(kInvalidInputDeadline).count();
    EXPECT_LE(ms, deadline_ms) << "INVALID_INPUT took longer than the deadline";
    EXPECT_EQ(gbc_test::status_name(got->result.status()), std::string("INVALID_INPUT"));
    EXPECT_EQ(got->result.failed_stage(), gbc::msg::STAGE_SEGMENT);
    EXPECT_EQ(got->result.reason(), expected->first);
    EXPECT_EQ(got->result.message(), expected->second);
    EXPECT_NE(got->result.message().find(c.name), std::string::npos) << "the sentence names the source";
    EXPECT_TRUE(got->result.contacts().empty());
    EXPECT_EQ(got->result.handle_part_id(), -1);
    sender.finished(id);
  }

  // The next good request is served.
  gbc::msg::MeshRequest good = gbc_test::request_for_file(mug.string(), 60000);
  gbc_test::restamp(good, "mug");
  const std::string good_id = good.request_id().to_string();
  ASSERT_TRUE(sender.send(good));
  ASSERT_TRUE(results.wait_for({good_id}, 60s)) << "no GraspResult for the mug after the bad requests";
  const auto mug_result = results.first(good_id);
  EXPECT_EQ(gbc_test::status_name(mug_result->result.status()), std::string("OK")) << mug_result->result.message();
  EXPECT_EQ(mug_result->result.contacts().size(), 4u);
  EXPECT_TRUE(mug_result->result.certificate().verified());

  // Exactly one answer each.
  std::this_thread::sleep_for(1500ms);
  for (const auto& [id, received] : results.all()) EXPECT_EQ(received.size(), 1u) << id;

  std::sort(latencies_ms.begin(), latencies_ms.end());
  std::cerr << "INVALID_INPUT latency (write -> GraspResult), ms: min " << latencies_ms.front() << ", max "
            << latencies_ms.back() << "\n";
  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) EXPECT_EQ(how, "exit 0") << instance << " did not stop cleanly on SIGTERM";
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
