#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace gbc {

/// Why a mesh file was refused. Each cause has its own process exit status (the value of the
/// enumerator) so scripts can tell them apart: `gbc inspect` exits with `exit_status(code)`.
/// 0 is success, 1 a generic failure and 2 a usage error, so the causes start at 10.
enum class MeshErrorCode : int {
  kFileNotFound = 10,             ///< no such file (or it is a directory)
  kUnreadable = 11,               ///< exists but cannot be opened or read (permissions, I/O)
  kEmptyFile = 12,                ///< zero bytes, or only whitespace
  kUnknownFormat = 13,            ///< not OBJ, PLY, STL, OFF, glTF or GLB by content and extension
  kMalformed = 14,                ///< recognised format, but the content does not parse
  kNonFiniteCoordinates = 15,     ///< a vertex coordinate is NaN or infinite
  kIndexOutOfRange = 16,          ///< a face refers to a vertex that does not exist
  kHeaderCountsExceedFile = 17,   ///< declared element counts need more bytes than the file has
  kTooLarge = 18,                 ///< more vertices, faces or bytes than MeshLoadOptions allows
  kNoTriangles = 19,              ///< parses, but holds no triangle with positive area
};

/// The process exit status for a refusal cause (10..19, one per cause).
constexpr int exit_status(MeshErrorCode code) { return static_cast<int>(code); }

/// Stable short name of a cause, e.g. "header-counts-exceed-file" (for JSON and logs).
const char* to_string(MeshErrorCode code);

/// A refused mesh file: `what()` is one sentence naming the file and the cause, with the
/// offending values; `code()` says which cause.
class MeshIntakeError : public std::runtime_error {
 public:
  MeshIntakeError(MeshErrorCode code, std::string path, const std::string& message)
      : std::runtime_error(message), code_(code), path_(std::move(path)) {}
  MeshErrorCode code() const { return code_; }
  const std::string& path() const { return path_; }

 private:
  MeshErrorCode code_;
  std::string path_;
};

}  // namespace gbc
