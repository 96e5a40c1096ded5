// Chaos (issue 8): two instances of every stage, each with its journal (--state-dir), serve a
// stream of at least 300 requests (the 762-vertex sphere, 24 in flight) while a random running stage
// instance is SIGKILLed every 20 results from the 30th to the 130th and started again (same name
// and state directory) 0.2-1.2 s later; kills may overlap (one instance of each stage is never
// killed: its memory is measured). Every request is answered exactly once (a KEEP_ALL reader
// counts every GraspResult sample), all OK, every restarted instance serves again and stops
// cleanly, and no service's memory grows: over the calm tail (from the 180th result, or later
// once the last restart is 20 results back, to the end; the stream grows so that this tail holds
// at least 100 requests) the private memory (smaps_rollup) of each never-killed instance grows by
// less than kGrowthBoundKb.
//
// Why that bound can fail: a request held for good costs at least its samples (the sphere's
// MeshRequest is 28 kB, its SegmentedMesh 34 kB, its PartModels and HandleChoice ~1 kB each,
// GraspResult ~3 kB): 240 leaked meshes are 6.5-8 MB in a segmenter, fitter or planner, above
// the bound; what legitimately grows is bounded and small here (finished ids, ~100 B each; the
// journal's 512 kB page cache; DDS bookkeeping of the peers' new participants, a few kB per
// restart), 0.3-1.2 MB in the runs measured. A leak of a few hundred bytes per request (or of the
// small samples only) is below what 240 requests can show: bench_services' soak measures that.
// Checked: keeping every SegmentedMesh in the fitter fails the test (see the closing note of
// issue 8).
//
// The kill schedule comes from a seed printed at the start; GBC_CHAOS_SEED=N repeats one.
//
// DDS domain 69 (tests/CMakeLists.txt); the only test of this executable. Labelled "heavy".
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "pipeline_client.h"
#include "process_memory.h"
#include "service_processes.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

constexpr std::size_t kRequests = 300;      // requests sent, at least: the stream goes on until the calm tail holds kCalmTail
constexpr std::size_t kCalmTail = 100;     // requests after the first memory reading, at least
constexpr std::size_t kInFlight = 24;
constexpr std::size_t kFirstKill = 30;     // results in at the first kill
constexpr std::size_t kKillEvery = 20;     // results between kills
constexpr std::size_t kLastKill = 150;     // no kill once this many results are in (6 kills)
constexpr std::size_t kMemoryFrom = 180;   // results in at the first memory reading (the calm tail), at the earliest
constexpr long long kGrowthBoundKb = 2048;
constexpr std::size_t kMemoryEvery = 30;   // results between the memory lines of the log

struct Instance {
  std::string stage;
  std::string name;
};

}  // namespace

TEST(ServicesPipeline, ChaosKillsOfRandomInstancesLoseAndRepeatNothing) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("chaos_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  const path object = dir / "sphere.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate sphere_762 --out '" + object.string() + "'", dir / "out.txt", dir / "err.txt"), 0)
      << gbc_test::read_text(dir / "err.txt");
  const std::vector<std::string> state_flags = {"--state-dir", (dir / "state").string()};

  const char* seed_text = std::getenv("GBC_CHAOS_SEED");
  const unsigned seed = seed_text != nullptr ? static_cast<unsigned>(std::strtoul(seed_text, nullptr, 10))
                                             : std::random_device{}();
  std::cerr << "chaos seed " << seed << " (GBC_CHAOS_SEED=" << seed << " repeats this schedule)\n";
  std::mt19937 rng(seed);

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "chaos");
  std::vector<Instance> instances;
  for (const char* stage : {"segmenter", "fitter", "classifier", "planner"}) {
    for (const char* copy : {"a", "b"}) instances.push_back({stage, std::string(stage) + "-" + copy});
  }
  std::vector<std::string> everyone;
  for (const Instance& i : instances) {
    pipeline.start(i.stage, i.name, state_flags);
    everyone.push_back(i.name);
  }
  gbc_test::ResultCollector results(pipeline.participant());
  gbc_test::RequestSender sender(pipeline.participant());
  ASSERT_TRUE(pipeline.wait_accepting(everyone));
  ASSERT_TRUE(sender.wait_matched(2, 30s)) << "the segmenters' MeshRequest readers did not match";
  ASSERT_TRUE(results.wait_matched(2, 30s)) << "the planners' GraspResult writers did not match";

  const gbc::msg::MeshRequest base = gbc_test::request_for_file(object.string(), 180000);
  std::vector<std::string> ids;
  std::set<std::string> outstanding;
  std::map<std::string, Clock::time_point> restart_due;  // killed instances and when they come back
  std::map<std::string, int> kills;
  std::map<std::string, std::pair<pid_t, long long>> memory_from;  // instance -> (pid, kB) at kMemoryFrom
  std::size_t next_kill = kFirstKill, next_memory_line = 0, last_restart_at = 0, memory_at = 0;
  // A last restart that takes long on a loaded machine moves the memory reading later: the stream
  // then grows so that the leak check still covers kCalmTail requests.
  std::size_t total = kRequests;
  int kill_count = 0;
  const auto started = Clock::now();
  const auto give_up = started + 120s;
  while ((ids.size() < total || !outstanding.empty() || !restart_due.empty()) && Clock::now() < give_up) {
    ASSERT_TRUE(gbc_test::top_up(sender, base, "chaos", total, kInFlight, ids, outstanding))
        << "request " << ids.size() << " could not be written";
    std::this_thread::sleep_for(20ms);
    gbc_test::drop_answered(outstanding, results, sender);
    const std::size_t answered = results.distinct();
    const auto now = Clock::now();
    for (auto it = restart_due.begin(); it != restart_due.end();) {
      if (now < it->second) {
        ++it;
        continue;
      }
      const Instance& i = *std::find_if(instances.begin(), instances.end(), [&](const Instance& x) { return x.name == it->first; });
      pipeline.start(i.stage, i.name, state_flags);
      it = restart_due.erase(it);
      last_restart_at = answered;
    }
    // The first reading comes once the kills are over and the last restart is some requests back.
    if (memory_from.empty() && answered >= kMemoryFrom && next_kill >= kLastKill && restart_due.empty() &&
        answered >= last_restart_at + 20) {
      memory_at = answered;
      total = std::max(kRequests, memory_at + kCalmTail);
      for (const Instance& i : instances) {
        if (kills.count(i.name) != 0) continue;  // survivors only: a restarted instance is still warming up
        const pid_t pid = pipeline.process(i.name).pid();
        memory_from[i.name] = {pid, gbc_test::private_memory_kb(pid)};
      }
    }
    if (answered >= next_memory_line) {
      std::cerr << "private kB at " << answered << " results:";
      for (const Instance& i : instances) {
        if (restart_due.count(i.name) == 0) std::cerr << " " << i.name << " " << gbc_test::private_memory_kb(pipeline.process(i.name).pid());
      }
      std::cerr << "\n";
      next_memory_line += kMemoryEvery;
    }
    if (next_kill < kLastKill && answered >= next_kill) {
      // Any running instance but the last never-killed one of its stage, whose memory is measured.
      std::vector<std::string> running;
      for (const Instance& i : instances) {
        if (restart_due.count(i.name) != 0) continue;
        const bool other_survivor = std::any_of(instances.begin(), instances.end(), [&](const Instance& x) {
          return x.stage == i.stage && x.name != i.name && kills.count(x.name) == 0;
        });
        if (kills.count(i.name) != 0 || other_survivor) running.push_back(i.name);
      }
      const std::string victim = running[std::uniform_int_distribution<std::size_t>(0, running.size() - 1)(rng)];
      gbc_test::ChildProcess& child = pipeline.process(victim);
      child.kill();
      EXPECT_EQ(child.how_it_ended(), "signal 9") << victim << " had ended before the kill";
      std::error_code ec;
      gbc_test::fs::rename(child.log(), path(child.log()).replace_extension(".killed-" + std::to_string(++kill_count) + ".log"), ec);
      const auto delay = std::chrono::milliseconds(std::uniform_int_distribution<int>(200, 1200)(rng));
      restart_due[victim] = Clock::now() + delay;
      ++kills[victim];
      std::cerr << "kill " << kill_count << ": " << victim << " at " << answered << " results, "
                << std::chrono::duration<double>(Clock::now() - started).count() << " s; back after " << delay.count()
                << " ms\n";
      next_kill += kKillEvery;
    }
  }
  const double stream_s = std::chrono::duration<double>(Clock::now() - started).count();
  std::cerr << total << " requests: " << results.distinct() << " answered in " << stream_s << " s, " << kill_count
            << " kills\n";
  EXPECT_TRUE(outstanding.empty()) << outstanding.size() << " requests unanswered after 120 s, e.g. " << *outstanding.begin();
  EXPECT_EQ(kill_count, static_cast<int>((kLastKill - kFirstKill + kKillEvery - 1) / kKillEvery));

  std::this_thread::sleep_for(3s);  // late duplicates (a takeover race) would come within a few heartbeats
  const auto all = results.all();
  const std::set<std::string> sent(ids.begin(), ids.end());
  ASSERT_EQ(sent.size(), total);
  int duplicates = 0, missing = 0;
  std::map<std::string, int> by_status;
  for (const std::string& id : ids) {
    auto it = all.find(id);
    if (it == all.end()) {
      ++missing;
      continue;
    }
    if (it->second.size() != 1) {
      ++duplicates;
      std::string detail;
      for (const auto& got : it->second) {
        const auto& t = got.result.trace();
        detail += "\n  at " + std::to_string(std::chrono::duration<double>(got.at - started).count()) + " s: " +
                  t.segment().instance().to_string() + " " + t.fit().instance().to_string() + " " +
                  t.classify().instance().to_string() + " " + t.plan().instance().to_string() + " (planned at " +
                  std::to_string((t.plan().started_ns() - gbc::dds::wall_clock_ns()) / 1e9) + " s from now)";
      }
      ADD_FAILURE() << it->second.size() << " GraspResults for " << id << ":" << detail;
    }
    const gbc::msg::GraspResult& r = it->second.front().result;
    ++by_status[gbc_test::status_name(r.status())];
    EXPECT_EQ(r.status(), gbc::msg::STATUS_OK) << id << ": " << gbc_test::status_name(r.status()) << " " << r.message();
  }
  for (const auto& [id, received] : all) EXPECT_EQ(sent.count(id), 1u) << "a GraspResult for a request never sent: " << id;
  EXPECT_EQ(duplicates, 0);
  EXPECT_EQ(missing, 0);
  std::cerr << "statuses:";
  for (const auto& [s, n] : by_status) std::cerr << " " << s << " " << n;
  std::cerr << "\nkills:";
  for (const auto& [name, n] : kills) std::cerr << " " << name << " " << n;
  std::cerr << "\n";

  // Memory of the instances never killed, over the calm tail (kMemoryFrom results to the end).
  ASSERT_FALSE(memory_from.empty()) << "no memory reading: the kills and restarts ended too late in the stream";
  int measured = 0;
  for (const Instance& i : instances) {
    gbc_test::ChildProcess& child = pipeline.process(i.name);
    auto from = memory_from.find(i.name);
    if (from == memory_from.end()) {
      std::cerr << "memory: " << i.name << " was killed, not measured\n";
      continue;
    }
    ASSERT_EQ(from->second.first, child.pid()) << i.name << " was restarted, but never killed by the test";
    const long long now_kb = gbc_test::private_memory_kb(child.pid());
    ASSERT_GT(from->second.second, 0) << i.name;
    ASSERT_GT(now_kb, 0) << i.name;
    std::cerr << "memory: " << i.name << " private " << from->second.second << " kB at " << memory_at << " results, "
              << now_kb << " kB at the end (" << (now_kb - from->second.second) << " kB)\n";
    EXPECT_LT(now_kb - from->second.second, kGrowthBoundKb)
        << i.name << "'s private memory grew from " << from->second.second << " kB to " << now_kb << " kB over "
        << total - memory_at << " requests";
    ++measured;
  }
  EXPECT_GE(measured, 4) << "one instance of every stage is never killed";

  for (const Instance& i : instances) EXPECT_TRUE(pipeline.process(i.name).running()) << i.name << " is not running at the end";
  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) EXPECT_EQ(how, "exit 0") << instance;
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
