// Scale-out: 1 segmenter, 3 fitters, 1 classifier and 2 planners share a stream of 200 requests
// (the 762-vertex sphere, the cheapest generated object, so that the stream fits two cores); one
// fitter is frozen (SIGSTOP) and then SIGKILLed in the middle. Every request is answered exactly once (a KEEP_ALL reader of
// gbc/GraspResult counts the samples per request id: no duplicate, none missing), all OK, and the
// work was spread: the results in before the kill name all three fitters in trace.fit.instance.
//
// DDS domain 62 (tests/CMakeLists.txt); the only test of this executable. Labelled "heavy".
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "dds/rendezvous.h"
#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

constexpr int kRequests = 200;
constexpr int kKillAfter = kRequests / 2;  // results in when fitter-b is frozen
// Frozen at least this long before the kill: below the 1 s stale time of the fast timings, so its
// peers still count it live and leave it its share of the new requests, which it never fits...
constexpr auto kFrozenBeforeKill = std::chrono::milliseconds(400);
// ...and longer if no request it owns was sent since the freeze (on a loaded machine the stream
// can stall behind the classifier and planners: once all of fitter-b's share had been fitted before
// the freeze and nothing new reached it, the kill tested no takeover). Past the stale time its peers
// declare it dead while it is frozen and take its share over all the same.
constexpr auto kFrozenAtMost = std::chrono::seconds(5);
constexpr std::size_t kInFlight = 24;       // outstanding requests (the MeshRequest writer keeps 64)

}  // namespace

TEST(ServicesPipeline, ScaleOutAnswersEveryRequestOnceWhenAFitterIsKilled) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("scale_out_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  const path object = dir / "sphere.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate sphere_762 --out '" + object.string() + "'", dir / "out.txt", dir / "err.txt"), 0)
      << gbc_test::read_text(dir / "err.txt");

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "scale_out");
  const std::vector<std::string> fitters = {"fitter-a", "fitter-b", "fitter-c"};
  const std::vector<std::string> planners = {"planner-a", "planner-b"};
  std::vector<std::string> everyone = {"segmenter-1", "classifier-1"};
  pipeline.start("segmenter", "segmenter-1");
  for (const std::string& f : fitters) {
    pipeline.start("fitter", f);
    everyone.push_back(f);
  }
  pipeline.start("classifier", "classifier-1");
  for (const std::string& p : planners) {
    pipeline.start("planner", p);
    everyone.push_back(p);
  }
  gbc_test::ResultCollector results(pipeline.participant());
  gbc_test::RequestSender sender(pipeline.participant());
  ASSERT_TRUE(pipeline.wait_accepting(everyone));
  ASSERT_TRUE(sender.wait_matched(1, 30s)) << "the segmenter's MeshRequest reader did not match";
  ASSERT_TRUE(results.wait_matched(static_cast<int>(planners.size()), 30s)) << "the planners' GraspResult writers did not match";

  const gbc::msg::MeshRequest base = gbc_test::request_for_file(object.string(), 180000);
  std::vector<std::string> ids;
  std::set<std::string> outstanding;
  std::map<std::string, int> fit_before_kill;
  std::set<std::string> open_at_kill;  // requests unanswered when fitter-b died
  bool killed = false;
  bool frozen = false;
  Clock::time_point frozen_at{};
  std::size_t sent_at_freeze = 0;
  const auto started = Clock::now();
  Clock::time_point kill_time{};
  const auto give_up = started + 240s;
  while ((ids.size() < kRequests || !outstanding.empty()) && Clock::now() < give_up) {
    ASSERT_TRUE(gbc_test::top_up(sender, base, "stream", kRequests, kInFlight, ids, outstanding))
        << "request " << ids.size() << " could not be written";
    std::this_thread::sleep_for(20ms);
    gbc_test::drop_answered(outstanding, results, sender);
    if (!frozen && results.distinct() >= static_cast<std::size_t>(kKillAfter)) {
      // Freeze fitter-b first (SIGSTOP) and keep streaming for less than the stale time, so that
      // requests it owns pile up unfitted in its hands whatever the machine's speed; then kill it.
      ASSERT_EQ(::kill(pipeline.process("fitter-b").pid(), SIGSTOP), 0);
      frozen = true;
      frozen_at = Clock::now();
      sent_at_freeze = ids.size();
    }
    const auto owned_by_b_since_freeze = [&] {
      for (std::size_t i = sent_at_freeze; i < ids.size(); ++i) {
        if (fitters[static_cast<std::size_t>(gbc::dds::rendezvous_owner(fitters, ids[i]))] == "fitter-b" &&
            outstanding.count(ids[i]) > 0) {
          return true;
        }
      }
      return false;
    };
    if (frozen && !killed && Clock::now() - frozen_at >= kFrozenBeforeKill &&
        (owned_by_b_since_freeze() || Clock::now() - frozen_at >= kFrozenAtMost)) {
      pipeline.process("fitter-b").kill();
      for (const auto& [id, received] : results.all()) ++fit_before_kill[received.front().result.trace().fit().instance().to_string()];
      for (const std::string& id : outstanding) {
        if (!results.first(id)) open_at_kill.insert(id);
      }
      killed = true;
      kill_time = Clock::now();
      std::cerr << "SIGKILLed fitter-b after " << results.distinct() << " results, "
                << std::chrono::duration<double>(kill_time - started).count() << " s into the stream ("
                << open_at_kill.size() << " requests outstanding, frozen for "
                << std::chrono::duration<double, std::milli>(kill_time - frozen_at).count() << " ms)\n";
    }
  }
  const double stream_s = std::chrono::duration<double>(Clock::now() - started).count();
  std::cerr << kRequests << " requests: " << results.distinct() << " answered in " << stream_s << " s\n";
  EXPECT_TRUE(killed) << "fitter-b was never killed";
  EXPECT_TRUE(outstanding.empty()) << outstanding.size() << " requests unanswered after 240 s, e.g. " << *outstanding.begin();

  // Late duplicates (a takeover race) would arrive within a few stale periods.
  std::this_thread::sleep_for(3s);
  const auto all = results.all();
  const std::set<std::string> sent(ids.begin(), ids.end());
  ASSERT_EQ(sent.size(), static_cast<std::size_t>(kRequests));
  std::map<std::string, int> by_status, fit_all, plan_all;
  int duplicates = 0, missing = 0;
  for (const std::string& id : ids) {
    auto it = all.find(id);
    if (it == all.end()) {
      ++missing;
      ADD_FAILURE() << "no GraspResult for " << id;
      continue;
    }
    if (it->second.size() != 1) {
      ++duplicates;
      ADD_FAILURE() << it->second.size() << " GraspResults for " << id << " (planners "
                    << it->second.front().result.trace().plan().instance().to_string() << ", "
                    << it->second.back().result.trace().plan().instance().to_string() << ")";
    }
    const gbc::msg::GraspResult& r = it->second.front().result;
    ++by_status[gbc_test::status_name(r.status())];
    ++fit_all[r.trace().fit().instance().to_string()];
    ++plan_all[r.trace().plan().instance().to_string()];
    EXPECT_EQ(r.status(), gbc::msg::STATUS_OK) << id << ": " << gbc_test::status_name(r.status()) << " " << r.message();
  }
  for (const auto& [id, received] : all) EXPECT_EQ(sent.count(id), 1u) << "a GraspResult for a request never sent: " << id;
  EXPECT_EQ(duplicates, 0);
  EXPECT_EQ(missing, 0);

  std::cerr << "statuses:";
  for (const auto& [s, n] : by_status) std::cerr << " " << s << " " << n;
  std::cerr << "\nfitters before the kill:";
  for (const auto& [f, n] : fit_before_kill) std::cerr << " " << f << " " << n;
  std::cerr << "\nfitters overall:";
  for (const auto& [f, n] : fit_all) std::cerr << " " << f << " " << n;
  std::cerr << "\nplanners overall:";
  for (const auto& [p, n] : plan_all) std::cerr << " " << p << " " << n;
  std::cerr << "\n";
  for (const std::string& f : fitters) EXPECT_GT(fit_before_kill[f], 0) << f << " served nothing before the kill";

  // The requests fitter-b owned (rendezvous over the three) and had not answered when it died:
  // the survivors took them over (or fitter-b's PartModels got out just before it died).
  int owned_by_b = 0, taken_over = 0;
  for (const std::string& id : open_at_kill) {
    if (fitters[static_cast<std::size_t>(gbc::dds::rendezvous_owner(fitters, id))] != "fitter-b") continue;
    ++owned_by_b;
    auto it = all.find(id);
    if (it != all.end() && it->second.front().result.trace().fit().instance().to_string() != "fitter-b") ++taken_over;
  }
  std::cerr << open_at_kill.size() << " requests open at the kill, " << owned_by_b << " of them fitter-b's; "
            << taken_over << " taken over by the surviving fitters\n";
  EXPECT_GT(taken_over, 0) << "the kill tested no takeover";
  for (const std::string& p : planners) EXPECT_GT(plan_all[p], 0) << p << " served nothing";

  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) {
    EXPECT_EQ(how, instance == "fitter-b" ? "signal 9" : "exit 0") << instance;
  }
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
