// Recorded traffic replayed (issue 7): the test records a run of the whole pipeline with the
// library's Recorder (every gbc topic, serialized CDR in SQLite), then
//  1. replays its MeshRequests into a fresh pipeline: the same GraspResults come out;
//  2. replays its SegmentedMesh and HandleChoice samples into a lone planner: the planner's
//     results are the same again (the test a stage author runs after changing one stage).
//
// DDS domain 64 (tests/CMakeLists.txt); the only test of this executable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <string>
#include <vector>

#include "dds/recording.h"
#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::fs::path;
using namespace std::chrono_literals;

// The parts of a result a replay must reproduce exactly (trace and timings differ by design).
void expect_same_grasp(const gbc::msg::GraspResult& a, const gbc::msg::GraspResult& b, const std::string& what) {
  SCOPED_TRACE(what + " " + a.request_id().to_string());
  EXPECT_EQ(a.status(), gbc::msg::STATUS_OK) << a.message();
  EXPECT_EQ(b.status(), a.status()) << b.message();
  EXPECT_EQ(b.handle_part_id(), a.handle_part_id());
  EXPECT_TRUE(b.contacts() == a.contacts());
  EXPECT_TRUE(b.certificate() == a.certificate());
  EXPECT_TRUE(b.quality() == a.quality());
  EXPECT_EQ(b.seed(), a.seed());
}

gbc::dds::ReplayOptions replay_only(std::vector<gbc::dds::Topic> topics) {
  gbc::dds::ReplayOptions o;
  o.topics = std::move(topics);
  o.as_fast_as_possible = true;
  o.wait_for_readers = 30s;
  return o;
}

}  // namespace

TEST(ServicesPipeline, RecordedTrafficReplaysToTheSameGrasps) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("replay_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  std::vector<std::string> files;
  for (const std::string object : {"mug", "bottle"}) {
    files.push_back((dir / (object + ".ply")).string());
    ASSERT_EQ(gbc_test::run_gbc("generate " + object + " --out '" + files.back() + "'", dir / "out.txt", dir / "err.txt"), 0)
        << gbc_test::read_text(dir / "err.txt");
  }
  const std::string recording = (dir / "run.db3").string();
  std::map<std::string, gbc::msg::GraspResult> original;

  {  // The recorded run.
    gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "replay_record");
    for (const char* stage : {"segmenter", "fitter", "classifier", "planner"}) pipeline.start(stage, std::string(stage) + "-1");
    gbc::dds::RecordingWriter file(recording);
    gbc::dds::Recorder recorder(pipeline.participant(), file,
                                {gbc::dds::Topic::kMeshRequest, gbc::dds::Topic::kSegmentedMesh,
                                 gbc::dds::Topic::kPartModels, gbc::dds::Topic::kHandleChoice,
                                 gbc::dds::Topic::kGraspResult});
    gbc_test::ResultCollector results(pipeline.participant());
    gbc_test::RequestSender sender(pipeline.participant());
    ASSERT_TRUE(pipeline.wait_accepting({"segmenter-1", "fitter-1", "classifier-1", "planner-1"}));
    ASSERT_TRUE(sender.wait_matched(2, 30s)) << "the segmenter's and the recorder's MeshRequest readers";
    std::vector<std::string> ids;
    for (const std::string& f : files) {
      gbc::msg::MeshRequest request = gbc_test::request_for_file(f);
      gbc_test::restamp(request, "replay");
      ASSERT_TRUE(sender.send(request));
      ids.push_back(request.request_id().to_string());
    }
    ASSERT_TRUE(results.wait_for(ids, 90s));
    std::this_thread::sleep_for(500ms);  // the recorder's own GraspResult copies
    recorder.stop();
    for (const std::string& id : ids) original.emplace(id, results.first(id)->result);
    const auto counts = recorder.counts();
    EXPECT_EQ(counts.at(gbc::dds::Topic::kMeshRequest), 2u);
    EXPECT_EQ(counts.at(gbc::dds::Topic::kHandleChoice), 2u);
    EXPECT_EQ(counts.at(gbc::dds::Topic::kGraspResult), 2u);
  }
  const gbc::dds::RecordingReader file(recording);

  {  // 1. The requests into a fresh pipeline.
    gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "replay_requests");
    for (const char* stage : {"segmenter", "fitter", "classifier", "planner"}) pipeline.start(stage, std::string(stage) + "-2");
    gbc_test::ResultCollector results(pipeline.participant());
    ASSERT_TRUE(pipeline.wait_accepting({"segmenter-2", "fitter-2", "classifier-2", "planner-2"}));
    ASSERT_TRUE(results.wait_matched(1, 30s));
    const gbc::dds::ReplayReport report =
        gbc::dds::replay(pipeline.participant(), file, replay_only({gbc::dds::Topic::kMeshRequest}));
    EXPECT_EQ(report.sent.at(gbc::dds::Topic::kMeshRequest), 2u);
    std::vector<std::string> ids;
    for (const auto& [id, r] : original) ids.push_back(id);
    ASSERT_TRUE(results.wait_for(ids, 90s));
    for (const auto& [id, r] : original) {
      expect_same_grasp(r, results.first(id)->result, "fresh pipeline");
      EXPECT_EQ(results.all().at(id).size(), 1u) << "one result per replayed request";
    }
  }

  {  // 2. The planner's inputs into a lone planner.
    gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "replay_planner");
    pipeline.start("planner", "planner-3");
    gbc_test::ResultCollector results(pipeline.participant());
    ASSERT_TRUE(pipeline.wait_accepting({"planner-3"}));
    ASSERT_TRUE(results.wait_matched(1, 30s));
    const gbc::dds::ReplayReport report = gbc::dds::replay(
        pipeline.participant(), file, replay_only({gbc::dds::Topic::kSegmentedMesh, gbc::dds::Topic::kHandleChoice}));
    EXPECT_EQ(report.sent.at(gbc::dds::Topic::kSegmentedMesh), 2u);
    EXPECT_EQ(report.sent.at(gbc::dds::Topic::kHandleChoice), 2u);
    std::vector<std::string> ids;
    for (const auto& [id, r] : original) ids.push_back(id);
    ASSERT_TRUE(results.wait_for(ids, 90s));
    for (const auto& [id, r] : original) {
      expect_same_grasp(r, results.first(id)->result, "lone planner");
      EXPECT_EQ(results.first(id)->result.trace().plan().instance().to_string(), "planner-3");
    }
  }
}
