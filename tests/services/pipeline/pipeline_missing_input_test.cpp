// The planner joins a request's SegmentedMesh (segmenter) and HandleChoice (classifier): when one
// of them never reaches it, the request's deadline ends the wait and the GraspResult names the
// stage whose output was missing, so an operator looks at the right service. Only the planner
// runs; the test publishes the inputs itself.
//
// DDS domain 72 (tests/CMakeLists.txt); the only test of this executable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "gbc/HandleChoice.h"
#include "gbc/SegmentedMesh.h"
#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using namespace std::chrono_literals;

template <typename Sample>
void stamp(Sample& s, const std::string& id, std::int64_t timeout_ns) {
  s.request_id(id);
  s.object_id("missing-input");
  s.stamp_ns(gbc::dds::wall_clock_ns());
  s.deadline_ns(s.stamp_ns() + timeout_ns);
  s.status(gbc::msg::STATUS_OK);
}

bool wait_matched(eprosima::fastdds::dds::DataWriter* writer, std::chrono::milliseconds timeout) {
  const auto until = gbc_test::Clock::now() + timeout;
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  while (gbc_test::Clock::now() < until) {
    if (writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK && matched.current_count >= 1) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

}  // namespace

TEST(ServicesPipeline, PlannerTimeoutNamesTheStageWhoseOutputNeverCame) {
  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "missing_input");
  pipeline.start("planner", "planner-1");
  gbc_test::ResultCollector results(pipeline.participant());
  eprosima::fastdds::dds::DataWriter* choices = pipeline.participant().create_writer(gbc::dds::Topic::kHandleChoice);
  eprosima::fastdds::dds::DataWriter* meshes = pipeline.participant().create_writer(gbc::dds::Topic::kSegmentedMesh);
  ASSERT_TRUE(pipeline.wait_accepting({"planner-1"}));
  ASSERT_TRUE(results.wait_matched(1, 30s)) << "the planner's GraspResult writer did not match";
  ASSERT_TRUE(wait_matched(choices, 30s)) << "the planner's HandleChoice reader did not match";
  ASSERT_TRUE(wait_matched(meshes, 30s)) << "the planner's SegmentedMesh reader did not match";

  // An OK HandleChoice whose SegmentedMesh never comes: the segmenter's output is missing.
  const std::string no_mesh = gbc_test::make_request_id("nomesh");
  gbc::msg::HandleChoice choice;
  stamp(choice, no_mesh, 1'500'000'000);
  ASSERT_TRUE(choices->write(&choice));
  // A SegmentedMesh whose HandleChoice never comes: the classifier's output is missing.
  const std::string no_choice = gbc_test::make_request_id("nochoice");
  gbc::msg::SegmentedMesh mesh;
  stamp(mesh, no_choice, 1'500'000'000);
  ASSERT_TRUE(meshes->write(&mesh));

  ASSERT_TRUE(results.wait_for({no_mesh, no_choice}, 30s)) << results.distinct() << " of 2 answered";
  const gbc::msg::GraspResult lacking_mesh = results.first(no_mesh)->result;
  EXPECT_EQ(lacking_mesh.status(), gbc::msg::STATUS_TIMEOUT);
  EXPECT_EQ(lacking_mesh.failed_stage(), gbc::msg::STAGE_SEGMENT);
  EXPECT_NE(lacking_mesh.message().find("SegmentedMesh"), std::string::npos) << lacking_mesh.message();
  const gbc::msg::GraspResult lacking_choice = results.first(no_choice)->result;
  EXPECT_EQ(lacking_choice.status(), gbc::msg::STATUS_TIMEOUT);
  EXPECT_EQ(lacking_choice.failed_stage(), gbc::msg::STAGE_CLASSIFY);
  EXPECT_NE(lacking_choice.message().find("HandleChoice"), std::string::npos) << lacking_choice.message();
  // Exactly one answer each, and the planner keeps serving.
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(results.all().at(no_mesh).size(), 1u);
  EXPECT_EQ(results.all().at(no_choice).size(), 1u);
  EXPECT_TRUE(pipeline.process("planner-1").running());
}
