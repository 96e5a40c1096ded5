#include "dds/service_main.h"

#include <ctime>
#include <iostream>
#include <stdexcept>

#include "command_line.h"
#include "dds/installed_file.h"

namespace gbc::dds {

namespace {

// The DDS Security identity of a stage: its subdirectory of the --secure directory.
std::string stage_identity(gbc::msg::PipelineStage stage) {
  switch (stage) {
    case gbc::msg::STAGE_SEGMENT: return "segmenter";
    case gbc::msg::STAGE_FIT: return "fitter";
    case gbc::msg::STAGE_CLASSIFY: return "classifier";
    case gbc::msg::STAGE_PLAN: return "planner";
    default: break;
  }
  throw std::logic_error("stage_identity: not a service stage");
}

int positive(const cli::CommandLine& cmd, const std::string& name, long long min_value) {
  const long long v = cmd.integer_option(name);
  if (v < min_value || v > 1'000'000'000LL) {
    throw cli::UsageError(name + " must be in [" + std::to_string(min_value) + ", 1e9], got " + cmd.option(name));
  }
  return static_cast<int>(v);
}

}  // namespace

std::optional<ServiceSetup> parse_service_command_line(const std::string& program, const std::string& summary,
                                                       gbc::msg::PipelineStage stage, int argc, char** argv) {
  const StageRuntimeOptions defaults;
  cli::CommandLine cmd(program + " [--domain N] [--instance NAME] [--config FILE.yaml] [--qos FILE.xml] [options]",
                       summary +
                           "\n\nDDS transports and the participant lease come from FASTRTPS_DEFAULT_PROFILES_FILE "
                           "(deploy/dds/local.xml on one host); endpoint QoS from --qos. SIGINT or SIGTERM stops "
                           "the service after the request in hand; exit status 0 then, 1 on a fatal error, 2 on "
                           "a usage error.");
  cmd.add_option("--domain", "N", "DDS domain id (0..232; keep <= 100)", "0");
  cmd.add_option("--instance", "NAME", "unique instance name (default <stage>-<pid>@<host>)");
  cmd.add_option("--config", "FILE.yaml", "library options (common/config/gbc_defaults.yaml lists every key)");
  cmd.add_option("--qos", "FILE.xml", "endpoint QoS profiles", default_qos_file());
  cmd.add_option("--heartbeat-ms", "T", "ServiceStatus period", std::to_string(defaults.heartbeat_period_ms));
  cmd.add_option("--stale-ms", "T", "a silent peer is dead after this; its requests move to the survivors",
                 std::to_string(defaults.stale_after_ms));
  cmd.add_option("--warmup-ms", "T", "listen for peers this long before taking work", std::to_string(defaults.warmup_ms));
  cmd.add_option("--timeout-ms", "T", "timeout of requests that set none", std::to_string(defaults.default_timeout_ms));
  cmd.add_option("--max-pending", "N", "requests held at most", std::to_string(defaults.max_pending));
  cmd.add_option("--secure", "DIR",
                 "DDS Security with the files of deploy/security/make-identities.sh in DIR (ca.pem, governance.p7s "
                 "and this stage's identity, DIR/<stage>/)");
  cmd.add_option("--state-dir", "DIR",
                 "keep this instance's journal in DIR (needs --instance): accepted requests (segmenter) and answered "
                 "ids survive a restart; without it nothing is persisted");
  cmd.add_flag("--state-fsync", "every journal commit waits for the disk (survives a power loss too; slower)");
  cmd.add_flag("--print-config", "print the effective library options as YAML and exit");
  std::vector<std::string> args(argv + 1, argv + argc);
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return std::nullopt;
  }
  ServiceSetup setup;
  setup.runtime.stage = stage;
  setup.runtime.participant.domain = positive(cmd, "--domain", 0);
  if (setup.runtime.participant.domain > 232) throw cli::UsageError("--domain must be in [0, 232], got " + cmd.option("--domain"));
  if (cmd.has_option("--instance")) setup.runtime.instance = cmd.option("--instance");
  setup.runtime.participant.qos_file = cmd.option("--qos");
  if (cmd.has_option("--secure")) {
    if (cmd.option("--secure").empty()) throw cli::UsageError("--secure needs a directory");
    setup.runtime.participant.security = {cmd.option("--secure"), stage_identity(stage), HandshakeStallAction::kRestartProcess};
  }
  setup.runtime.heartbeat_period_ms = positive(cmd, "--heartbeat-ms", 10);
  setup.runtime.stale_after_ms = positive(cmd, "--stale-ms", 20);
  setup.runtime.warmup_ms = positive(cmd, "--warmup-ms", 0);
  setup.runtime.default_timeout_ms = positive(cmd, "--timeout-ms", 1);
  setup.runtime.max_pending = static_cast<std::size_t>(positive(cmd, "--max-pending", 1));
  if (cmd.has_option("--state-dir")) {
    setup.runtime.state_dir = cmd.option("--state-dir");
    if (setup.runtime.state_dir.empty()) throw cli::UsageError("--state-dir needs a directory");
    // The journal is found again by the instance name; the default name holds the process id.
    if (!cmd.has_option("--instance")) {
      throw cli::UsageError("--state-dir needs --instance NAME (a name that stays the same across restarts)");
    }
  }
  setup.runtime.state_fsync = cmd.flag("--state-fsync");
  if (setup.runtime.state_fsync && setup.runtime.state_dir.empty()) throw cli::UsageError("--state-fsync needs --state-dir");
  if (setup.runtime.stale_after_ms <= setup.runtime.heartbeat_period_ms) {
    throw cli::UsageError("--stale-ms (" + cmd.option("--stale-ms") + ") must exceed --heartbeat-ms (" +
                          cmd.option("--heartbeat-ms") + ")");
  }
  if (cmd.has_option("--config")) setup.config = load_stage_config(cmd.option("--config"));
  if (cmd.flag("--print-config")) {
    std::cout << describe(setup.config);
    return std::nullopt;
  }
  return setup;
}

int service_main(const std::string& program, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << program << ": " << e.what() << "\n(see " << program << " --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": fatal: " << e.what() << "\n";
    return 1;
  }
}

void log_line(const std::string& instance, const std::string& text) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::cerr << stamp << " " << instance << ": " << text << std::endl;
}

}  // namespace gbc::dds
