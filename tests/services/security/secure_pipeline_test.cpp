// The four services started with --secure still grasp the mug (issue 8, "DDS Security"): `gbc
// submit --secure` (the tools identity) gets the same grasp as the in-process `gbc plan` with the
// same seed, a controller-identity reader in this process receives the result, and an
// unsecured participant on the same domain sees neither a heartbeat nor a result. DDS domain 67.
//
// Fast DDS 2.9 leaves a few percent of the secured participant pairs that start together
// unauthenticated for good (see security_access_test.cpp): an attempt that ends in a TIMEOUT (a
// stage never heard its peer) or whose planner never matched the controller is inconclusive and
// repeated with fresh processes; any other outcome is judged.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline_client.h"
#include "security_files.h"
#include "service_processes.h"

namespace {

using gbc_security_test::fs::path;
using gbc_security_test::ScratchDir;
using nlohmann::json;
using namespace std::chrono_literals;

const char* const kStages[] = {"segmenter", "fitter", "classifier", "planner"};
constexpr int kAttempts = 3;
constexpr int kExitTimeout = 6;  // gbc submit: no result in time

TEST(SecurePipeline, SecuredServicesGraspTheMugLikeGbcPlan) {
  ScratchDir scratch("pipeline");
  const path ids = scratch / "ids", mesh = scratch / "mug.ply";
  ASSERT_TRUE(gbc_security_test::make_identities(ids));
  ASSERT_EQ(gbc_test::run_gbc("generate mug --out '" + mesh.string() + "'", scratch / "gen.out", scratch / "gen.err"), 0)
      << gbc_test::read_text(scratch / "gen.err");
  ASSERT_EQ(gbc_test::run_gbc("plan '" + mesh.string() + "' --seed 1 --json '" + (scratch / "plan.json").string() + "'",
                              scratch / "plan.out", scratch / "plan.err"),
            0)
      << gbc_test::read_text(scratch / "plan.err");
  const json local = json::parse(gbc_test::read_text(scratch / "plan.json"));

  bool judged = false;
  for (int attempt = 1; attempt <= kAttempts && !judged; ++attempt) {
    // This process: a controller (secured; the only secured participant here) and an outsider.
    gbc::dds::ParticipantOptions controller_options;
    controller_options.domain = GBC_TEST_DOMAIN;
    controller_options.name = "secure-pipeline-controller";
    controller_options.security = {ids.string(), "controller"};
    gbc::dds::Participant controller(controller_options);
    gbc_test::ResultCollector controller_results(controller);
    gbc::dds::ParticipantOptions outsider_options;
    outsider_options.domain = GBC_TEST_DOMAIN;
    outsider_options.name = "secure-pipeline-outsider";
    gbc::dds::Participant outsider(outsider_options);
    gbc_test::ResultCollector outsider_results(outsider);
    gbc_test::StatusWatcher outsider_status(outsider);

    std::vector<std::unique_ptr<gbc_test::ChildProcess>> services;
    for (const char* stage : kStages) {
      std::vector<std::string> argv = {gbc_test::service_binary(stage), "--domain", std::to_string(GBC_TEST_DOMAIN),
                                       "--instance", std::string(stage) + "-1", "--secure", ids.string()};
      for (const std::string& a : gbc_test::ServicePipeline::fast_timings()) argv.push_back(a);
      services.push_back(std::make_unique<gbc_test::ChildProcess>(
          argv, path(GBC_TEST_BINARY_DIR) / ("secure_pipeline_" + std::string(stage) + "_" + std::to_string(attempt) + ".log")));
    }
    const auto logs = [&] {
      std::string text;
      for (auto& s : services) {
        text += "\n--- " + s->log().string() + " (" + s->how_it_ended() + "):\n" + gbc_test::tail_of(s->log(), 1500);
      }
      return text;
    };
    // Stops the services; the outsider on the same domain must have heard nothing, the whole run long.
    const auto stop_all = [&] {
      std::map<std::string, std::string> how;
      for (auto it = services.rbegin(); it != services.rend(); ++it) how[(*it)->log().filename().string()] = (*it)->stop();
      EXPECT_EQ(outsider_results.samples(), 0u) << "a GraspResult reached an outsider";
      for (const char* stage : kStages) {
        EXPECT_FALSE(outsider_status.latest(std::string(stage) + "-1").has_value())
            << stage << "'s heartbeat reached an outsider";
      }
      return how;
    };
    // The planner's GraspResult writer authenticated with the controller: the services are up.
    if (!controller_results.wait_matched(1, 30s)) {
      for (auto& s : services) ASSERT_TRUE(s->running()) << "a service ended at start:" << logs();
      std::cerr << "[security test] attempt " << attempt << " inconclusive: no planner matched the controller\n";
      stop_all();
      continue;
    }

    const std::string n = std::to_string(attempt);
    const path out = scratch / ("submit_" + n + ".json"), err = scratch / ("submit_" + n + ".err");
    const int submit = gbc_test::run_gbc("submit '" + mesh.string() + "' --domain " + std::to_string(GBC_TEST_DOMAIN) +
                                             " --secure '" + ids.string() +
                                             "' --seed 1 --timeout 30 --wait-for-services 20 --json",
                                         out, err);
    const std::string submitted = gbc_test::read_text(out);
    if (submit == kExitTimeout) {
      std::cerr << "[security test] attempt " << attempt << " inconclusive: gbc submit timed out:\n"
                << gbc_test::read_text(err) << logs() << "\n";
      stop_all();
      continue;
    }
    judged = true;
    ASSERT_EQ(submit, 0) << gbc_test::read_text(err) << submitted << logs();
    const json grasp = json::parse(submitted, nullptr, false);
    ASSERT_FALSE(grasp.is_discarded()) << "gbc submit --json printed no JSON document:\n" << submitted;
    EXPECT_EQ(grasp["status"], "OK");
    EXPECT_EQ(grasp["object_id"], "mug");
    ASSERT_TRUE(grasp["certificate"].is_object()) << grasp.dump(1);
    EXPECT_TRUE(grasp["certificate"]["verified"].get<bool>());
    EXPECT_EQ(grasp["handle"]["part"], local["handle"]["part"]);
    EXPECT_EQ(grasp["contacts"].size(), local["contacts"].size());
    for (std::size_t i = 0; i < local["contacts"].size() && i < grasp["contacts"].size(); ++i) {
      EXPECT_EQ(grasp["contacts"][i]["vertex"], local["contacts"][i]["vertex"]) << "contact " << i;
    }
    EXPECT_NEAR(grasp["quality"].get<double>(), local["quality"].get<double>(),
                1e-12 * std::fabs(local["quality"].get<double>()));
    EXPECT_EQ(grasp["trace"]["segment"], "segmenter-1");
    EXPECT_EQ(grasp["trace"]["plan"], "planner-1");

    // The controller identity received the same result.
    const std::string id = grasp["request_id"].get<std::string>();
    ASSERT_TRUE(controller_results.wait_for({id}, 10s)) << "the controller did not receive " << id;
    EXPECT_EQ(controller_results.first(id)->result.status(), gbc::msg::STATUS_OK);

    for (const auto& [log, how] : stop_all()) EXPECT_EQ(how, "exit 0") << log << " did not stop cleanly on SIGTERM";
  }
  EXPECT_TRUE(judged) << "every one of " << kAttempts << " attempts ended in a TIMEOUT or without a matched planner";
}

}  // namespace
