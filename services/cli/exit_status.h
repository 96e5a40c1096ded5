#pragma once

namespace gbc::cli {

/// Exit statuses of `gbc`. A refused input mesh exits with `exit_status(MeshErrorCode)`
/// (10-19, one per cause, see common/mesh/mesh_intake_error.h and `gbc inspect -h`).
enum ExitStatus : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< a bug or an unexpected failure; the message says what
  kExitUsage = 2,          ///< a command-line mistake
  kExitOutputError = 3,    ///< an output file could not be written
};

}  // namespace gbc::cli
