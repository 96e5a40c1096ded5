#pragma once

#include <string>
#include <string_view>

#include "mesh/length_unit.h"

namespace gbc {

/// The mesh file formats gbc accepts.
enum class MeshFormat { kObj, kPlyAscii, kPlyBinary, kStlAscii, kStlBinary, kOff, kGltf, kGlb };

/// "obj", "ply-ascii", "ply-binary", "stl-ascii", "stl-binary", "off", "gltf", "glb".
const char* to_string(MeshFormat format);

/// Limits a scan enforces (see MeshLoadOptions for the defaults and their meaning).
struct MeshFileLimits {
  long long max_vertices = 5'000'000;  ///< vertices declared or counted
  long long max_faces = 5'000'000;     ///< polygons declared or counted
};

/// What a pre-parse found; the file is safe to hand to assimp afterwards.
struct MeshFileScan {
  MeshFormat format = MeshFormat::kObj;     ///< detected from content first, extension second
  long long vertices = -1;                  ///< declared (PLY, OFF) or counted (OBJ, STL); -1 for glTF/GLB
  long long faces = -1;                     ///< polygons declared or counted; -1 for glTF/GLB
  LengthUnit declared_unit = LengthUnit::kAuto;  ///< unit a header comment states, kAuto if none
  std::string unit_statement;               ///< the comment text that stated it
};

/// Detects the format of a file's bytes and validates them before any allocation driven by
/// the file's own counts: header counts against the file size (PLY ascii needs >= 2 bytes per
/// number, binary PLY its exact element sizes, OFF >= 2 bytes per number, binary STL
/// 84 + 50 n bytes, GLB its declared length), counts against the limits, and for every format
/// but glTF/GLB a full pass over the data checking that numbers parse, coordinates are finite
/// and face indices exist. Detection: PLY by "ply", GLB by "glTF", OFF by its keyword, binary
/// STL by its exact size (or an .stl name), ASCII STL by "solid"+"facet", glTF by ".gltf" and
/// a JSON object, OBJ by ".obj" or OBJ keywords on the first data line. glTF/GLB JSON is only
/// checked for LINE_LOOP primitives, which assimp 5.2 may crash on (refused as kMalformed).
///
/// @param path  used for the extension and in messages only.
/// @param bytes the whole file.
/// @throws MeshIntakeError with a one-sentence message naming `path`, the cause and the values.
MeshFileScan scan_mesh_file(const std::string& path, std::string_view bytes,
                            const MeshFileLimits& limits = {});

}  // namespace gbc
