#pragma once

namespace gbc::dds {

/// Makes SIGINT and SIGTERM set a process-wide flag instead of killing the process, so that a
/// service or tool finishes what it holds and leaves cleanly (DDS entities deleted, files
/// closed). Idempotent.
void install_stop_signals();

/// Whether SIGINT or SIGTERM arrived since install_stop_signals().
bool stop_signalled();

}  // namespace gbc::dds
