#pragma once

// The DDS flags every gbc tool takes (submit, status, watch, record, replay).

#include <string>

#include "command_line.h"
#include "dds/participant.h"

namespace gbc::cli {

/// Declares --domain N (default 0), --qos FILE.xml (default deploy/dds/qos.xml), --secure DIR
/// (DDS Security with the files of deploy/security/make-identities.sh) and --identity NAME (the
/// identity in DIR, default "tools") on `cmd`.
void add_participant_options(CommandLine& cmd);

/// The participant a tool joins with: the parsed --domain, --qos and --secure/--identity, named
/// "gbc-<tool>-<pid>".
/// @throws UsageError when --domain is outside [0, 232], or --identity comes without --secure.
dds::ParticipantOptions participant_options(const CommandLine& cmd, const std::string& tool);

}  // namespace gbc::cli
