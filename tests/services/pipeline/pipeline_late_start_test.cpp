// A late-starting classifier serves the requests published before it came up: the segmenter,
// fitter and planner run, a few requests are published and get stuck (nothing classifies them),
// then the classifier starts 2 s later and every request is answered OK by it (PartModels is
// TRANSIENT_LOCAL: the fitter's samples wait for late readers).
//
// DDS domain 63 (tests/CMakeLists.txt); the only test of this executable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

}  // namespace

TEST(ServicesPipeline, LateClassifierServesEarlierRequests) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("late_start_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  const std::vector<std::string> objects = {"mug", "hammer", "sphere_762"};
  std::vector<std::string> files;
  for (const std::string& object : objects) {
    files.push_back((dir / (object + ".ply")).string());
    ASSERT_EQ(gbc_test::run_gbc("generate " + object + " --out '" + files.back() + "'", dir / "out.txt", dir / "err.txt"), 0)
        << gbc_test::read_text(dir / "err.txt");
  }

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "late_start");
  for (const char* stage : {"segmenter", "fitter", "planner"}) pipeline.start(stage, std::string(stage) + "-1");
  gbc_test::ResultCollector results(pipeline.participant());
  gbc_test::RequestSender sender(pipeline.participant());
  ASSERT_TRUE(pipeline.wait_accepting({"segmenter-1", "fitter-1", "planner-1"}));
  ASSERT_TRUE(sender.wait_matched(1, 30s)) << "the segmenter's MeshRequest reader did not match";
  ASSERT_TRUE(results.wait_matched(1, 30s)) << "the planner's GraspResult writer did not match";

  std::vector<std::string> ids;
  for (const std::string& file : files) {
    gbc::msg::MeshRequest request = gbc_test::request_for_file(file, 120000);
    gbc_test::restamp(request, "late");
    ASSERT_TRUE(sender.send(request));
    ids.push_back(request.request_id().to_string());
  }
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(results.distinct(), 0u) << "a result came out without a classifier";
  // The fitter has published (or is publishing) PartModels nobody reads yet.
  const auto fitter_status = pipeline.status().latest("fitter-1");
  if (fitter_status) std::cerr << "fitter-1 processed " << fitter_status->processed() << " before the classifier started\n";

  const auto classifier_started = Clock::now();
  pipeline.start("classifier", "classifier-late");
  ASSERT_TRUE(results.wait_for(ids, 90s)) << "only " << results.distinct() << " of " << ids.size()
                                          << " requests answered within 90 s of the classifier's start";
  std::cerr << "all answered " << std::chrono::duration<double>(Clock::now() - classifier_started).count()
            << " s after the classifier was started\n";
  std::this_thread::sleep_for(1s);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    SCOPED_TRACE(objects[i]);
    const auto all = results.all();
    ASSERT_EQ(all.count(ids[i]), 1u);
    EXPECT_EQ(all.at(ids[i]).size(), 1u) << "answered more than once";
    const gbc::msg::GraspResult& r = all.at(ids[i]).front().result;
    EXPECT_EQ(gbc_test::status_name(r.status()), std::string("OK")) << r.message();
    EXPECT_EQ(r.trace().classify().instance().to_string(), "classifier-late");
    EXPECT_EQ(r.contacts().size(), 4u);
    EXPECT_TRUE(r.certificate().verified());
    sender.finished(ids[i]);
  }

  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) EXPECT_EQ(how, "exit 0") << instance << " did not stop cleanly on SIGTERM";
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
