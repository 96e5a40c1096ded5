// Nothing lost across a restart of every service (issue 8): the four services run with a state
// directory (--state-dir, services/dds/request_journal.h); a client publishes 50 requests, waits
// until the segmenter lists all of them as accepted (journaled) and leaves, so that its
// TRANSIENT_LOCAL history cannot bring them back. When the 15th result arrives the segmenter is
// SIGKILLed, and when 5 more have come out of the rest of the pipeline (requests it had already
// segmented) the planner, fitter and classifier are: the segmenter's journal still holds those 5
// as unanswered, and the planner's own journal says they are answered. All four are started
// again with the same instance names and state directory; the segmenter offers everything it
// holds again. A controller that stayed (a KEEP_ALL reader counting every sample) then holds 50
// results, one per request, all OK: nothing answered before the kill is answered again, and the
// segmenter's journal has let every request go.
//
// DDS domain 68 (tests/CMakeLists.txt); the only test of this executable.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dds/request_journal.h"
#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

constexpr int kRequests = 50;
constexpr std::size_t kKillAt = 15;       // results in when the segmenter is killed
constexpr std::size_t kAnsweredAfter = 5;  // results after that when the rest are killed

const std::vector<std::pair<std::string, std::string>> kServices = {
    {"segmenter", "segmenter-1"}, {"planner", "planner-1"}, {"fitter", "fitter-1"}, {"classifier", "classifier-1"}};

// Keeps the log of a killed incarnation (a restart truncates "<name>_<instance>.log").
void keep_log(gbc_test::ChildProcess& child) {
  std::error_code ec;
  gbc_test::fs::rename(child.log(), path(child.log()).replace_extension(".killed.log"), ec);
}

}  // namespace

TEST(ServicesPipeline, AcceptedRequestsAreAnsweredOnceAfterEveryServiceIsKilled) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("restart_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  const path object = dir / "sphere.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate sphere_762 --out '" + object.string() + "'", dir / "out.txt", dir / "err.txt"), 0)
      << gbc_test::read_text(dir / "err.txt");
  const std::string state = (dir / "state").string();
  const std::vector<std::string> state_flags = {"--state-dir", state};

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "restart");
  std::vector<std::string> everyone;
  for (const auto& [stage, name] : kServices) {
    pipeline.start(stage, name, state_flags);
    everyone.push_back(name);
  }
  gbc_test::ResultCollector results(pipeline.participant());  // the controller: stays throughout
  ASSERT_TRUE(pipeline.wait_accepting(everyone));
  ASSERT_TRUE(results.wait_matched(1, 30s)) << "the planner's GraspResult writer did not match";

  // The client: its own participant, gone once its requests are accepted.
  std::vector<std::string> ids;
  {
    gbc::dds::ParticipantOptions options;
    options.domain = pipeline.domain();
    options.name = "restart-client";
    gbc::dds::Participant client(options);
    gbc_test::RequestSender sender(client);
    ASSERT_TRUE(sender.wait_matched(1, 30s)) << "the segmenter's MeshRequest reader did not match";
    const gbc::msg::MeshRequest base = gbc_test::request_for_file(object.string(), 120000);
    for (int i = 0; i < kRequests; ++i) {
      gbc::msg::MeshRequest request = base;
      gbc_test::restamp(request, "restart");
      request.object_id("sphere-" + std::to_string(i));
      ASSERT_TRUE(sender.send(request)) << "request " << i << " could not be written";
      ids.push_back(request.request_id().to_string());
    }
    std::set<std::string> accepted;
    const auto until = Clock::now() + 30s;
    while (accepted.size() < ids.size() && Clock::now() < until) {
      if (const auto s = pipeline.status().latest("segmenter-1")) {
        for (const auto& id : s->accepted()) accepted.insert(id.to_string());
      }
      std::this_thread::sleep_for(20ms);
    }
    for (const std::string& id : ids) ASSERT_EQ(accepted.count(id), 1u) << id << " was never listed as accepted";
  }  // the client leaves: only the journal holds the requests now

  ASSERT_TRUE(results.wait_for_count(kKillAt, 60s)) << "only " << results.distinct() << " results before the kill";
  pipeline.process("segmenter-1").kill();
  const std::size_t segmenter_killed_at = results.distinct();
  ASSERT_TRUE(results.wait_for_count(segmenter_killed_at + kAnsweredAfter, 60s))
      << "the pipeline answered nothing the segmenter had segmented before its kill";
  for (const auto& [stage, name] : kServices) ::kill(pipeline.process(name).pid(), SIGKILL);
  const std::size_t before_kill = results.distinct();
  for (const auto& [stage, name] : kServices) {
    gbc_test::ChildProcess& child = pipeline.process(name);
    child.kill();  // reaps it
    EXPECT_EQ(child.how_it_ended(), "signal 9") << name;
    keep_log(child);
  }
  std::cerr << "SIGKILLed the segmenter with " << segmenter_killed_at << " results in, the rest with " << before_kill
            << " of " << kRequests << "\n";
  ASSERT_LT(before_kill, static_cast<std::size_t>(kRequests)) << "every request was answered before the kill: nothing tested";

  const auto restarted_at = Clock::now();
  for (const auto& [stage, name] : kServices) pipeline.start(stage, name, state_flags);
  ASSERT_TRUE(pipeline.wait_accepting(everyone));
  const bool all_in = results.wait_for(ids, 90s);
  std::this_thread::sleep_for(3s);  // a duplicate would come within a few heartbeats
  EXPECT_TRUE(all_in) << "only " << results.distinct() << " of " << kRequests << " answered 90 s after the restart";

  const auto all = results.all();
  const std::set<std::string> sent(ids.begin(), ids.end());
  int duplicates = 0, after_restart = 0;
  for (const std::string& id : ids) {
    auto it = all.find(id);
    if (it == all.end()) {
      ADD_FAILURE() << "no GraspResult for " << id;
      continue;
    }
    if (it->second.size() != 1) {
      ++duplicates;
      ADD_FAILURE() << it->second.size() << " GraspResults for " << id;
    }
    const gbc::msg::GraspResult& r = it->second.front().result;
    EXPECT_EQ(r.status(), gbc::msg::STATUS_OK) << id << ": " << gbc_test::status_name(r.status()) << " " << r.message();
    if (it->second.front().at > restarted_at) ++after_restart;
  }
  for (const auto& [id, received] : all) EXPECT_EQ(sent.count(id), 1u) << "a GraspResult for a request never sent: " << id;
  EXPECT_EQ(duplicates, 0);
  std::cerr << all.size() << " requests answered (" << after_restart << " after the restart), " << results.samples()
            << " GraspResult samples\n";

  // The restarted segmenter held again the requests unanswered when it died, among them those
  // answered while it was down: more than were unanswered at the last kill.
  const std::string log = gbc_test::read_text(pipeline.process("segmenter-1").log());
  const std::size_t held_at = log.find(" accepted requests held again");
  ASSERT_NE(held_at, std::string::npos) << "the restarted segmenter took nothing from its journal; its log:\n" << log;
  const std::size_t number_at = log.rfind(' ', held_at - 1) + 1;
  const int held = std::stoi(log.substr(number_at, held_at - number_at));
  std::cerr << "the restarted segmenter held " << held << " requests again\n";
  EXPECT_GT(held, kRequests - static_cast<int>(before_kill)) << "no request answered while the segmenter was down was replayed";

  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) EXPECT_EQ(how, "exit 0") << instance;
  // Every request is answered: the segmenter's journal holds none, the planner's knows them all.
  gbc::dds::RequestJournalOptions journal;
  journal.directory = state;
  journal.instance = "segmenter-1";
  EXPECT_EQ(gbc::dds::RequestJournal(journal).unanswered_count(), 0u);
  journal.instance = "planner-1";
  const gbc::dds::RequestJournal planner(journal);
  for (const std::string& id : ids) EXPECT_TRUE(planner.is_answered(id)) << id;
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
