// gbc record: store every sample of gbc topics, serialized (CDR), in an SQLite file (rosbag2-like,
// services/dds/recording.h).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include "command_line.h"
#include "dds/stop_signal.h"
#include "dds/participant.h"
#include "dds/recording.h"
#include "exit_status.h"
#include "subcommands.h"
#include "tool_participant.h"

namespace gbc::cli {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

/// "T1,T2" (full or short names) -> topics, each once, in the given order; empty text: `fallback`.
/// @throws UsageError naming the unknown topic.
std::vector<dds::Topic> parse_topic_list(const std::string& text, const std::vector<dds::Topic>& fallback) {
  if (text.empty()) return fallback;
  std::vector<dds::Topic> topics;
  std::set<dds::Topic> seen;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto begin = item.find_first_not_of(" \t"), end = item.find_last_not_of(" \t");
    if (begin == std::string::npos) continue;
    try {
      const dds::Topic t = dds::parse_topic(item.substr(begin, end - begin + 1));
      if (seen.insert(t).second) topics.push_back(t);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--topics: ") + e.what());
    }
  }
  if (topics.empty()) throw UsageError("--topics names no topic: '" + text + "'");
  return topics;
}

int run_record(const std::vector<std::string>& args) {
  CommandLine cmd(
      "gbc record --out RUN.db3 [--topics T1,T2,...] [--domain N] [--duration S] [--qos FILE.xml] [--overwrite]",
      "Joins DDS, subscribes to gbc topics and stores every valid sample as its serialized CDR payload "
      "(4-byte encapsulation header included, exactly the bytes on the wire) with its reception time "
      "(ns since the epoch) in an SQLite file with a rosbag2-like schema, readable with the sqlite3 shell:\n"
      "  topics(id, name, type, serialization_format, offered_qos_profiles)\n"
      "  messages(id, topic_id, timestamp, data)\n"
      "e.g. sqlite3 RUN.db3 \"select t.name, count(*) from messages m join topics t on t.id = m.topic_id group by "
      "t.name\". Readers use each topic's reader QoS (RELIABLE; TRANSIENT_LOCAL on the pipeline topics, so a "
      "recorder started late still receives the unfinished requests the writers keep; GraspResult is VOLATILE: "
      "only results published while recording). Stops on SIGINT / SIGTERM or after --duration, then prints the "
      "samples stored per topic. Replay with gbc replay.\n\n"
      "exit status: 0 recorded (even nothing); 1 DDS could not be joined, internal error; 2 usage error; 3 the "
      "file could not be created or a sample could not be stored.");
  cmd.add_option("--out", "RUN.db3", "the recording to create (an existing file is refused unless --overwrite)");
  cmd.add_flag("--overwrite", "replace an existing --out file");
  cmd.add_option("--topics", "T1,T2,...",
                 "topics to record, full (gbc/MeshRequest) or short (MeshRequest) names; default: all six");
  add_participant_options(cmd);
  cmd.add_option("--duration", "S", "stop after S seconds (0: until SIGINT / SIGTERM)", "0");
  cmd.set_positional_count(0, 0);
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  if (!cmd.has_option("--out") || cmd.option("--out").empty()) throw UsageError("--out RUN.db3 is required");
  const std::vector<dds::Topic> topics = parse_topic_list(
      cmd.option("--topics"), std::vector<dds::Topic>(dds::kAllTopics.begin(), dds::kAllTopics.end()));
  const dds::ParticipantOptions po = participant_options(cmd, "record");
  const double duration_s = cmd.number_option("--duration");
  if (!(duration_s >= 0) || !std::isfinite(duration_s)) {
    throw UsageError("--duration must be >= 0 s, got " + cmd.option("--duration"));
  }

  std::unique_ptr<dds::RecordingWriter> file;
  try {
    file = std::make_unique<dds::RecordingWriter>(cmd.option("--out"), cmd.flag("--overwrite"));
  } catch (const dds::RecordingError& e) {
    std::cerr << "gbc record: " << e.what() << "\n";
    return kExitOutputError;
  }
  std::unique_ptr<dds::Participant> participant;
  try {
    participant = std::make_unique<dds::Participant>(po);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc record: " << e.what() << "\n";
    return kExitInternalError;
  }

  dds::install_stop_signals();
  dds::Recorder recorder(*participant, *file, topics);
  std::cerr << "gbc record: recording";
  for (dds::Topic t : topics) std::cerr << " " << dds::topic_name(t);
  std::cerr << " on domain " << po.domain << " into " << cmd.option("--out")
            << (duration_s > 0 ? " for " + cmd.option("--duration") + " s" : " until SIGINT") << "\n";
  const auto start = Clock::now();
  const auto until = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
  while (!dds::stop_signalled() && (duration_s <= 0 || Clock::now() < until)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  recorder.stop();
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();

  const auto counts = recorder.counts();
  std::printf("%-20s %8s\n", "topic", "samples");
  for (dds::Topic t : topics) {
    std::printf("%-20s %8llu\n", dds::topic_name(t), static_cast<unsigned long long>(counts.at(t)));
  }
  std::printf("recorded %llu samples in %.1f s into %s\n", static_cast<unsigned long long>(recorder.total()),
              elapsed_s, cmd.option("--out").c_str());
  if (recorder.errors() > 0) {
    std::cerr << "gbc record: " << recorder.errors() << " samples could not be stored; last: " << recorder.last_error()
              << "\n";
    return kExitOutputError;
  }
  return kExitOk;
}

}  // namespace gbc::cli
