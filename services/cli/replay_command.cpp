// gbc replay: publish a recording (gbc record, services/dds/recording.h) again with its original timing.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "command_line.h"
#include "dds/stop_signal.h"
#include "dds/participant.h"
#include "dds/recording.h"
#include "exit_status.h"
#include "subcommands.h"
#include "tool_participant.h"

namespace gbc::cli {

std::vector<dds::Topic> parse_topic_list(const std::string& text, const std::vector<dds::Topic>& fallback);  // record_command.cpp

namespace {

double seconds_option(const CommandLine& cmd, const std::string& name, double max) {
  const double s = cmd.number_option(name);
  if (!(s >= 0) || s > max) throw UsageError(name + " must be in [0, " + std::to_string(static_cast<int>(max)) + "] s, got " + cmd.option(name));
  return s;
}

std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(std::llround(seconds * 1000.0)));
}

}  // namespace

int run_replay(const std::vector<std::string>& args) {
  CommandLine cmd(
      "gbc replay RUN.db3 [--rate R] [--as-fast-as-possible] [--topics T1,T2,...] [--domain N] "
      "[--wait-for-readers S] [--ack-timeout S] [--qos FILE.xml]",
      "Publishes a recording of gbc record again: one writer per recorded topic (its writer QoS from the "
      "profiles), waits until each has a matched reader (or --wait-for-readers passes), then writes every "
      "message, deserialized into its typed sample, in timestamp order with the original gaps divided by "
      "--rate (or none with --as-fast-as-possible), waits for the readers' acknowledgments and prints the "
      "samples sent per topic. Without --topics every recorded topic is replayed except gbc/ServiceStatus "
      "(heartbeats of processes that are gone would make live services see phantom peers; name it to replay "
      "it). To drive a fresh pipeline, replay only its input (--topics MeshRequest); to re-run one stage, "
      "replay that stage's inputs (e.g. --topics SegmentedMesh,HandleChoice into a lone planner).\n\n"
      "exit status: 0 every selected message sent and acknowledged (or no reader to wait for); 1 DDS could not be "
      "joined, nothing to replay (no message of the selected topics), messages that did not decode or could not be written, readers that did not acknowledge in time, "
      "internal error; 2 usage error; 3 the file is missing or not a recording; 130 stopped by SIGINT / SIGTERM.");
  cmd.add_positional("RUN.db3", "a recording of gbc record");
  cmd.set_positional_count(1, 1);
  cmd.add_option("--rate", "R", "play R times faster than recorded (0.5: half speed)", "1");
  cmd.add_flag("--as-fast-as-possible", "no gaps between samples");
  cmd.add_option("--topics", "T1,T2,...", "topics to replay (full or short names); default: all recorded but ServiceStatus");
  add_participant_options(cmd);
  cmd.add_option("--wait-for-readers", "S", "wait up to S seconds for every writer to match a reader", "5");
  cmd.add_option("--ack-timeout", "S", "wait up to S seconds for the acknowledgments after the last sample", "5");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  dds::ReplayOptions options;
  options.rate = cmd.number_option("--rate");
  if (!(options.rate > 0) || !std::isfinite(options.rate)) throw UsageError("--rate must be > 0, got " + cmd.option("--rate"));
  options.as_fast_as_possible = cmd.flag("--as-fast-as-possible");
  options.topics = parse_topic_list(cmd.option("--topics"), {});
  options.wait_for_readers = millis(seconds_option(cmd, "--wait-for-readers", 3600));
  options.ack_timeout = millis(seconds_option(cmd, "--ack-timeout", 3600));
  options.stop_requested = [] { return dds::stop_signalled(); };
  options.log = [](const std::string& text) { std::cerr << "gbc replay: " << text << "\n"; };
  const dds::ParticipantOptions po = participant_options(cmd, "replay");

  std::unique_ptr<dds::RecordingReader> recording;
  try {
    recording = std::make_unique<dds::RecordingReader>(cmd.positional()[0]);
  } catch (const dds::RecordingError& e) {
    std::cerr << "gbc replay: " << e.what() << "\n";
    return kExitOutputError;
  }
  for (dds::Topic t : options.topics) {
    if (!recording->find_topic(dds::topic_name(t))) {
      std::cerr << "gbc replay: " << cmd.positional()[0] << " has no " << dds::topic_name(t) << "\n";
    }
  }
  std::unique_ptr<dds::Participant> participant;
  try {
    participant = std::make_unique<dds::Participant>(po);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc replay: " << e.what() << "\n";
    return kExitInternalError;
  }

  dds::install_stop_signals();
  const auto start = std::chrono::steady_clock::now();
  const dds::ReplayReport report = dds::replay(*participant, *recording, options);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& skipped : report.skipped_topics) std::cerr << "gbc replay: skipped " << skipped << "\n";

  std::printf("%-20s %8s %8s\n", "topic", "recorded", "sent");
  std::uint64_t total = 0;
  for (const auto& [topic, sent] : report.sent) {
    const auto row = recording->find_topic(dds::topic_name(topic));
    std::printf("%-20s %8llu %8llu%s\n", dds::topic_name(topic),
                static_cast<unsigned long long>(row ? recording->message_count(row->id) : 0),
                static_cast<unsigned long long>(sent), report.matched.at(topic) ? "" : "   (no reader matched)");
    total += sent;
  }
  std::printf("sent %llu samples in %.2f s%s\n", static_cast<unsigned long long>(total), elapsed_s,
              report.stopped ? " (stopped)" : "");
  if (report.undecodable > 0) std::cerr << "gbc replay: " << report.undecodable << " messages did not decode\n";
  if (report.write_failures > 0) std::cerr << "gbc replay: " << report.write_failures << " writes were refused (latest: " << report.last_write_error << ")\n";
  if (report.stopped) return 130;
  if (report.sent.empty()) {
    std::cerr << "gbc replay: nothing to replay in " << cmd.positional()[0] << "\n";
    return kExitInternalError;
  }
  return report.undecodable == 0 && report.write_failures == 0 && report.acknowledged ? kExitOk : kExitInternalError;
}

}  // namespace gbc::cli
