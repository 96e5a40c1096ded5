// gbc status: the live service instances, from their ServiceStatus heartbeats.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "command_line.h"
#include "dds/grasp_result_convert.h"
#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "exit_status.h"
#include "gbc/ServiceStatus.h"
#include "subcommands.h"
#include "tool_participant.h"

namespace gbc::cli {

namespace {

std::string uptime_text(double s) {
  char text[32];
  if (s < 120) std::snprintf(text, sizeof text, "%.1f s", s);
  else if (s < 7200) std::snprintf(text, sizeof text, "%.1f min", s / 60);
  else std::snprintf(text, sizeof text, "%.1f h", s / 3600);
  return text;
}

// A table with columns as wide as their widest cell.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) line += std::string(width[i] - row[i].size() + 2, ' ');
    }
    std::cout << line << "\n";
  }
}

}  // namespace

int run_status(const std::vector<std::string>& args) {
  CommandLine cmd("gbc status [--domain N] [--wait S] [--json] [--qos FILE.xml]",
                  "Listens to gbc/ServiceStatus for --wait seconds and prints a table of the live service "
                  "instances, from their latest heartbeat: instance, stage, accepting (false while starting up "
                  "or draining), requests processed and failed, in flight, pending, uptime, host, pid and the "
                  "last error. An instance whose writer went away (stopped or lease expired) during the wait "
                  "is left out; age is the time since its latest heartbeat was written (clocks of other hosts "
                  "may differ). With --json, a list of {instance, stage, accepting, processed, failed, in_flight, "
                  "pending, uptime_s, host, pid, version, last_error, last_error_stamp_ns, age_s, "
                  "heartbeat_period_ms, sequence_number}.\n\n"
                  "exit status: 0 (also when no instance answered); 1 DDS could not be joined; 2 usage error.");
  add_participant_options(cmd);
  cmd.add_option("--wait", "S", "listen this long for heartbeats", "2");
  cmd.add_flag("--json", "print the instances as JSON");
  cmd.set_positional_count(0, 0);
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  const dds::ParticipantOptions po = participant_options(cmd, "status");
  const int domain = po.domain;
  const double wait_s = cmd.number_option("--wait");
  if (!(wait_s >= 0) || wait_s > 3600) throw UsageError("--wait must be in [0, 3600] s, got " + cmd.option("--wait"));

  std::mutex mutex;
  std::map<std::string, gbc::msg::ServiceStatus> latest;  // by instance
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> handles;
  dds::TakingListener<gbc::msg::ServiceStatus> listener(
      [&](gbc::msg::ServiceStatus&& s, const eprosima::fastdds::dds::SampleInfo& info) {
        std::lock_guard<std::mutex> lock(mutex);
        const std::string name = s.instance().to_string();
        handles[info.instance_handle] = name;
        auto it = latest.find(name);
        if (it == latest.end() || it->second.sequence_number() <= s.sequence_number()) latest[name] = std::move(s);
      },
      [&](const eprosima::fastdds::dds::SampleInfo& info) {  // the instance's writer is gone
        std::lock_guard<std::mutex> lock(mutex);
        auto it = handles.find(info.instance_handle);
        if (it != handles.end()) latest.erase(it->second);
      });
  std::unique_ptr<dds::Participant> participant;  // after the listener: deleted first
  try {
    participant = std::make_unique<dds::Participant>(po);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc status: " << e.what() << "\n";
    return kExitInternalError;
  }
  participant->create_reader(dds::Topic::kServiceStatus, &listener);
  std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<long long>(std::llround(wait_s * 1000))));
  participant.reset();

  const std::int64_t now = dds::wall_clock_ns();
  std::vector<gbc::msg::ServiceStatus> instances;
  for (auto& [name, s] : latest) instances.push_back(s);
  std::sort(instances.begin(), instances.end(), [](const auto& a, const auto& b) {
    return a.stage() != b.stage() ? a.stage() < b.stage() : a.instance().to_string() < b.instance().to_string();
  });

  if (cmd.flag("--json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : instances) {
      list.push_back({{"instance", s.instance().to_string()},
                      {"stage", dds::to_string(s.stage())},
                      {"accepting", s.accepting()},
                      {"processed", s.processed()},
                      {"failed", s.failed()},
                      {"in_flight", s.in_flight()},
                      {"pending", s.pending()},
                      {"uptime_s", s.uptime_s()},
                      {"host", s.host()},
                      {"pid", s.pid()},
                      {"version", s.version()},
                      {"last_error", s.last_error()},
                      {"last_error_stamp_ns", s.last_error_stamp_ns()},
                      {"age_s", static_cast<double>(now - s.stamp_ns()) * 1e-9},
                      {"heartbeat_period_ms", s.heartbeat_period_ms()},
                      {"sequence_number", s.sequence_number()}});
    }
    std::cout << list.dump(2) << "\n";
    return kExitOk;
  }
  if (instances.empty()) {
    std::cout << "no live gbc service instance on domain " << domain << " (listened " << cmd.option("--wait")
              << " s)\n";
    return kExitOk;
  }
  std::vector<std::vector<std::string>> rows = {{"instance", "stage", "accepting", "processed", "failed", "in_flight",
                                                 "pending", "uptime", "age", "host", "pid", "last error"}};
  for (const auto& s : instances) {
    char age[32];
    std::snprintf(age, sizeof age, "%.1f s", static_cast<double>(now - s.stamp_ns()) * 1e-9);
    rows.push_back({s.instance().to_string(), dds::to_string(s.stage()), s.accepting() ? "yes" : "no",
                    std::to_string(s.processed()), std::to_string(s.failed()), std::to_string(s.in_flight()),
                    std::to_string(s.pending()), uptime_text(s.uptime_s()), age, s.host(), std::to_string(s.pid()),
                    s.last_error().empty() ? "-" : s.last_error()});
  }
  print_table(rows);
  std::cout << instances.size() << " instance" << (instances.size() == 1 ? "" : "s") << " on domain " << domain
            << "\n";
  return kExitOk;
}

}  // namespace gbc::cli
