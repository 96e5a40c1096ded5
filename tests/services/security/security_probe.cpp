// security_probe: one DDS participant of the security tests, as a process of its own (Fast DDS
// 2.9 does not reliably deliver between two secured participants of one process, so each
// participant whose reception matters runs alone). It writes tagged GraspResult samples or
// counts the ones it reads, per tag, for a fixed time, then prints one line:
//
//   security_probe --domain N [--secure DIR --identity NAME] --write TAG [--period-ms P] --seconds S
//     -> "written K"
//   security_probe --domain N [--secure DIR --identity NAME] --read --seconds S
//     -> "received TAG=K TAG=K ..." (nothing after "received" when no sample came)
//   ... --peers [--name NAME] [--heal] [--until-epoch-ms T]
//     -> also "peer NAME authorized after X s|rejected|pending" per peer seen 2 s before the end, and
//        "restarts N" (how often --heal restarted the process for a stalled handshake)
//
// A sample's request id is "<TAG>-<n>". Exit status: 0 done; 3 the participant could not be
// created; 4 the endpoint could not be created (the message on stderr); 2 usage error.
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command_line.h"
#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "gbc/GraspResult.h"

namespace {

namespace dds = gbc::dds;
using Clock = std::chrono::steady_clock;

int probe(int argc, char** argv) {
  gbc::cli::CommandLine cmd("security_probe --domain N [--secure DIR --identity NAME] (--write TAG | --read) --seconds S",
                            "One participant of the DDS Security tests (tests/services/security).");
  cmd.add_option("--domain", "N", "DDS domain", "0");
  cmd.add_option("--secure", "DIR", "security files (deploy/security/make-identities.sh)");
  cmd.add_option("--identity", "NAME", "identity in DIR", "tools");
  cmd.add_option("--write", "TAG", "write GraspResult samples with request ids TAG-<n>");
  cmd.add_flag("--read", "count the GraspResult samples read, per tag");
  cmd.add_option("--period-ms", "P", "write period", "100");
  cmd.add_option("--seconds", "S", "how long to run", "5");
  cmd.add_option("--name", "NAME", "participant name", "");
  cmd.add_flag("--peers", "at the end, print one line per peer: \"peer NAME authorized|rejected|pending\"");
  cmd.add_flag("--heal", "restart the process when a handshake stalls (HandshakeStallAction::kRestartProcess)");
  cmd.add_option("--stall-seconds", "S", "a handshake pending this long is stalled", "6");
  cmd.add_option("--until-epoch-ms", "T", "run until this wall-clock time (ms since the epoch) instead of --seconds");
  cmd.add_flag("--dds-warnings", "print Fast DDS' warnings too (not only its errors)");
  cmd.parse(std::vector<std::string>(argv + 1, argv + argc));
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return 0;
  }
  if (cmd.has_option("--write") == cmd.flag("--read")) throw gbc::cli::UsageError("give exactly one of --write TAG and --read");
  if (cmd.flag("--dds-warnings")) eprosima::fastdds::dds::Log::SetVerbosity(eprosima::fastdds::dds::Log::Warning);
  dds::ParticipantOptions po;
  po.domain = static_cast<int>(cmd.integer_option("--domain"));
  po.name = cmd.option("--name").empty() ? "security-probe-" + cmd.option("--identity") : cmd.option("--name");
  if (cmd.has_option("--secure")) po.security = {cmd.option("--secure"), cmd.option("--identity")};
  if (cmd.flag("--heal")) po.security.on_stall = dds::HandshakeStallAction::kRestartProcess;
  po.security.stall_seconds = cmd.number_option("--stall-seconds");
  // An absolute deadline outlives a restart (the process executes itself again with its arguments).
  auto until = Clock::now() + std::chrono::milliseconds(static_cast<long long>(cmd.number_option("--seconds") * 1000));
  if (cmd.has_option("--until-epoch-ms")) {
    const auto left = std::chrono::system_clock::time_point(std::chrono::milliseconds(cmd.integer_option("--until-epoch-ms"))) -
                      std::chrono::system_clock::now();
    until = Clock::now() + std::chrono::duration_cast<Clock::duration>(left);
  }

  std::mutex mutex;
  std::map<std::string, int> received;
  dds::TakingListener<gbc::msg::GraspResult> listener([&](gbc::msg::GraspResult&& r, const eprosima::fastdds::dds::SampleInfo&) {
    const std::string id = r.request_id().to_string();
    std::lock_guard<std::mutex> lock(mutex);
    ++received[id.substr(0, id.rfind('-'))];
  });
  std::unique_ptr<dds::Participant> participant;  // after the listener: deleted first
  try {
    participant = std::make_unique<dds::Participant>(po);
  } catch (const std::exception& e) {
    std::cerr << "security_probe: " << e.what() << "\n";
    return 3;
  }
  // The peers 2 s before the end, while the other probes of a test (same --seconds) still run.
  std::string peers;
  std::thread snapshot;
  if (cmd.flag("--peers") && participant->handshakes() != nullptr) {
    snapshot = std::thread([&] {
      std::this_thread::sleep_until(until - std::chrono::seconds(2));
      std::ostringstream lines;
      for (const auto& peer : participant->handshakes()->peers()) {
        lines << "peer " << peer.name << " " << (peer.authorized ? "authorized" : peer.rejected ? "rejected" : "pending");
        if (peer.authorized) {
          lines << " after " << std::chrono::duration<double>(peer.authorized_at - peer.announced).count() << " s";
        }
        lines << "\n";
      }
      peers = lines.str();
    });
  }
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join{snapshot};
  try {
    if (cmd.has_option("--write")) {
      eprosima::fastdds::dds::DataWriter* writer = participant->create_writer(dds::Topic::kGraspResult);
      const auto period = std::chrono::milliseconds(cmd.integer_option("--period-ms"));
      int written = 0;
      while (Clock::now() < until) {
        gbc::msg::GraspResult r;
        r.request_id(cmd.option("--write") + "-" + std::to_string(written));
        if (writer->write(&r)) ++written;
        std::this_thread::sleep_for(period);
      }
      std::cout << "written " << written << std::endl;
    } else {
      participant->create_reader(dds::Topic::kGraspResult, &listener);
      while (Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      std::lock_guard<std::mutex> lock(mutex);
      std::cout << "received";
      for (const auto& [tag, n] : received) std::cout << " " << tag << "=" << n;
      std::cout << std::endl;
    }
  } catch (const std::runtime_error& e) {
    std::cerr << "security_probe: " << e.what() << "\n";
    return 4;
  }
  if (snapshot.joinable()) snapshot.join();
  std::cout << peers;
  if (cmd.flag("--peers")) std::cout << "restarts " << dds::handshake_restarts() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return probe(argc, argv);
  } catch (const gbc::cli::UsageError& e) {
    std::cerr << "security_probe: " << e.what() << "\n";
    return 2;
  }
}
