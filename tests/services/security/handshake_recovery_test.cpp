// Secured participants that start together all end authenticated with each other, without the
// test starting anything again (issue 8, "DDS Security"): Fast DDS 2.9.1 leaves a few percent
// of such pairs stalled for good (no handshake, no error); a gbc participant with
// HandshakeStallAction::kRestartProcess notices it (services/dds/handshake_watch.h) and restarts
// its process, which makes fresh handshakes. The participants are security_probe processes with
// --heal; each prints, 2 s before a common wall-clock deadline (which its restarts keep), the
// peers it sees and whether each is authorized. DDS domain 95.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "security_files.h"
#include "service_processes.h"

namespace {

using gbc_security_test::fs::path;
using gbc_security_test::ScratchDir;
using namespace std::chrono_literals;

constexpr int kParticipants = 7;  // 21 pairs per round: at ~3 % a stall in about every other round
constexpr int kRounds = 2;
// A stall is acted on after 3 s (--stall-seconds) by the greater GUID, after 9 s by the smaller one
// (handshake_watch.h); the probes print their peers 2 s before the round ends, so a round covers
// the slower side's restart, a fresh participant's discovery and its handshakes with 6 s to spare
// on a loaded machine (13 s rounds, 2 s short of that, failed once in a ctest -j4 of the suite).
constexpr auto kRound = 19s;

TEST(SecureHandshakes, EveryPairOfSecuredParticipantsStartedTogetherEndsAuthenticated) {
  ScratchDir scratch("handshakes");
  const path ids = scratch / "ids";
  ASSERT_TRUE(gbc_security_test::make_identities(ids, "--identities tools"));
  int restarts = 0;
  for (int round = 1; round <= kRounds; ++round) {
    const auto deadline = std::chrono::duration_cast<std::chrono::milliseconds>(
                              (std::chrono::system_clock::now() + kRound).time_since_epoch())
                              .count();
    std::vector<std::unique_ptr<gbc_test::ChildProcess>> probes;
    for (int i = 1; i <= kParticipants; ++i) {
      const std::string name = "p" + std::to_string(i);
      probes.push_back(std::make_unique<gbc_test::ChildProcess>(
          std::vector<std::string>{GBC_SECURITY_PROBE_PATH, "--domain", std::to_string(GBC_TEST_DOMAIN), "--secure",
                                   ids.string(), "--identity", "tools", "--name", name, "--read", "--peers", "--heal",
                                   "--stall-seconds", "3", "--until-epoch-ms", std::to_string(deadline)},
          path(GBC_TEST_BINARY_DIR) / ("handshakes_" + name + "_" + std::to_string(round) + ".log")));
    }
    for (auto& p : probes) {
      ASSERT_TRUE(p->wait_for_exit(60s)) << p->log() << " still runs after 60 s";
      ASSERT_EQ(p->how_it_ended(), "exit 0") << p->log() << ":\n" << gbc_test::tail_of(p->log());
    }
    for (int i = 1; i <= kParticipants; ++i) {
      const std::string log = gbc_test::read_text(probes[i - 1]->log());
      std::set<std::string> authorized;
      const std::regex peer_line("^peer (p[0-9]+) authorized after [0-9.e+-]+ s$");
      std::smatch m;
      std::string::size_type at = 0;
      while (at < log.size()) {
        const auto end = log.find('\n', at);
        const std::string line = log.substr(at, end == std::string::npos ? std::string::npos : end - at);
        if (std::regex_match(line, m, peer_line)) authorized.insert(m[1]);
        if (line.rfind("restarts ", 0) == 0) restarts += std::stoi(line.substr(9));
        if (end == std::string::npos) break;
        at = end + 1;
      }
      for (int j = 1; j <= kParticipants; ++j) {
        if (j == i) continue;
        EXPECT_EQ(authorized.count("p" + std::to_string(j)), 1u)
            << "round " << round << ": p" << i << " never authenticated p" << j << ":\n" << log;
      }
    }
  }
  // Not asserted (a round has no stall about half of the time): how often healing was needed.
  std::cerr << "[security test] " << restarts << " restarts for stalled handshakes in " << kRounds << " rounds of "
            << kParticipants << " participants\n";
}

}  // namespace
