#include "tool_participant.h"

#include <unistd.h>

#include "dds/installed_file.h"

namespace gbc::cli {

void add_participant_options(CommandLine& cmd) {
  cmd.add_option("--domain", "N", "DDS domain id", "0");
  cmd.add_option("--qos", "FILE.xml", "endpoint QoS profiles", dds::default_qos_file());
  cmd.add_option("--secure", "DIR", "DDS Security with the files of deploy/security/make-identities.sh in DIR");
  cmd.add_option("--identity", "NAME", "the identity in the --secure DIR (tools: all topics; controller: GraspResult)",
                 "tools");
}

dds::ParticipantOptions participant_options(const CommandLine& cmd, const std::string& tool) {
  const long long domain = cmd.integer_option("--domain");
  if (domain < 0 || domain > 232) throw UsageError("--domain must be in [0, 232], got " + cmd.option("--domain"));
  dds::ParticipantOptions po;
  po.domain = static_cast<int>(domain);
  po.name = "gbc-" + tool + "-" + std::to_string(getpid());
  po.qos_file = cmd.option("--qos");
  if (cmd.has_option("--secure")) {
    if (cmd.option("--secure").empty()) throw UsageError("--secure needs a directory");
    po.security = {cmd.option("--secure"), cmd.option("--identity")};
  } else if (cmd.has_option("--identity")) {
    throw UsageError("--identity " + cmd.option("--identity") + " needs --secure DIR");
  }
  return po;
}

}  // namespace gbc::cli
