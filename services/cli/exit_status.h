#pragma once

namespace gbc::cli {

/// Exit statuses of `gbc`. A refused input mesh exits with `exit_status(MeshErrorCode)`
/// (10-19, one per cause, see common/mesh/mesh_intake_error.h and `gbc inspect -h`).
enum ExitStatus : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< a bug or an unexpected failure; the message says what
  kExitUsage = 2,          ///< a command-line mistake
  kExitOutputError = 3,    ///< an output file could not be written
  kExitNoGrasp = 4,        ///< `gbc plan`: no force-closure grasp on the handle (NO_GRASP, any reason)
  kExitUnverified = 5,     ///< `gbc plan`: a grasp was found but its certificate did not verify (a bug)
  kExitTimeout = 6,        ///< `gbc submit`, `gbc watch`: a result did not arrive in time (TIMEOUT)
};

}  // namespace gbc::cli
