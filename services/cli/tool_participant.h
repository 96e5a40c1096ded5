#pragma once

// The DDS flags every gbc tool takes (submit, status, watch, record, replay).

#include <string>

#include "command_line.h"
#include "dds/participant.h"

namespace gbc::cli {

/// Declares --domain N (default 0) and --qos FILE.xml (default deploy/dds/qos.xml) on `cmd`.
void add_participant_options(CommandLine& cmd);

/// The participant a tool joins with: the parsed --domain and --qos, named "gbc-<tool>-<pid>".
/// @throws UsageError when --domain is outside [0, 232].
dds::ParticipantOptions participant_options(const CommandLine& cmd, const std::string& tool);

}  // namespace gbc::cli
