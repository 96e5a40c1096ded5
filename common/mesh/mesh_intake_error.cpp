#include "mesh/mesh_intake_error.h"

namespace gbc {

const char* to_string(MeshErrorCode code) {
  switch (code) {
    case MeshErrorCode::kFileNotFound: return "file-not-found";
    case MeshErrorCode::kUnreadable: return "unreadable";
    case MeshErrorCode::kEmptyFile: return "empty-file";
    case MeshErrorCode::kUnknownFormat: return "unknown-format";
    case MeshErrorCode::kMalformed: return "malformed";
    case MeshErrorCode::kNonFiniteCoordinates: return "non-finite-coordinates";
    case MeshErrorCode::kIndexOutOfRange: return "index-out-of-range";
    case MeshErrorCode::kHeaderCountsExceedFile: return "header-counts-exceed-file";
    case MeshErrorCode::kTooLarge: return "too-large";
    case MeshErrorCode::kNoTriangles: return "no-triangles";
  }
  return "unknown";
}

}  // namespace gbc
