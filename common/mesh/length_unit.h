#pragma once

#include <string>

namespace gbc {

/// The length unit a mesh file's coordinates are in; gbc works in metres inside.
///
/// `kAuto` rule (applied by load_mesh, in this order):
///  1. the file says so: a PLY/OBJ/OFF comment that mentions "unit" together with
///     "millimet"/"mm" means millimetres (SolidWorks writes "length unit = millimeters"),
///     with "metre"/"meter"/"m" means metres; glTF and GLB are metres by specification;
///  2. otherwise the bounding-box diagonal decides: above kAutoMillimetreDiagonal (5 file
///     units) the file is read as millimetres, else as metres. Grasped objects are 1 cm to
///     2 m across, i.e. diagonals of 0.01-3.5 in metres and 10-3500 in millimetres; the
///     workshop tools (mm) have diagonals of 100-400.
enum class LengthUnit { kMetre, kMillimetre, kAuto };

/// Bounding-box diagonal (in file units) above which `kAuto` reads a file as millimetres.
inline constexpr double kAutoMillimetreDiagonal = 5.0;

/// "m" -> kMetre, "mm" -> kMillimetre, "auto" -> kAuto.
/// @throws std::invalid_argument naming the offending text for anything else.
LengthUnit parse_length_unit(const std::string& text);

/// "m", "mm" or "auto".
const char* to_string(LengthUnit unit);

/// Metres per file unit: 1 for kMetre, 0.001 for kMillimetre.
/// @throws std::invalid_argument for kAuto (it must be resolved first).
double metres_per_unit(LengthUnit unit);

}  // namespace gbc
