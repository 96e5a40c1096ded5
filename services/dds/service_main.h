#pragma once

#include <functional>
#include <optional>
#include <string>

#include "config/stage_config.h"
#include "dds/stage_runtime.h"

namespace gbc::dds {

/// What every stage process is started with.
struct ServiceSetup {
  StageRuntimeOptions runtime;  ///< domain, instance, QoS file, heartbeat and timing
  StageConfig config;           ///< the library options (--config FILE; defaults without it)
};

/// Parses the flags every service takes: --domain N, --instance NAME, --config FILE.yaml,
/// --qos FILE.xml, --heartbeat-ms T, --stale-ms T, --warmup-ms T, --timeout-ms T,
/// --max-pending N, --state-dir DIR, --state-fsync, --secure DIR, --print-config, --help. The participant's transports come from the usual
/// Fast DDS variable FASTRTPS_DEFAULT_PROFILES_FILE (deploy/dds/local.xml for one host).
/// @return the setup, or nullopt when --help or --print-config printed what was asked.
/// @throws std::invalid_argument for a bad flag or value (main prints it with the usage).
std::optional<ServiceSetup> parse_service_command_line(const std::string& program, const std::string& summary,
                                                       gbc::msg::PipelineStage stage, int argc, char** argv);

/// main() of a service: runs `body`, logs any exception with the program's name and returns a
/// non-zero exit status (2 for a usage error, 1 otherwise); 0 when `body` returns normally.
int service_main(const std::string& program, const std::function<void()>& body);

/// One log line on stderr: "<ISO time> <instance>: <text>".
void log_line(const std::string& instance, const std::string& text);

}  // namespace gbc::dds
