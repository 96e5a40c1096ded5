#include "mesh/length_unit.h"

#include <stdexcept>

namespace gbc {

LengthUnit parse_length_unit(const std::string& text) {
  if (text == "m") return LengthUnit::kMetre;
  if (text == "mm") return LengthUnit::kMillimetre;
  if (text == "auto") return LengthUnit::kAuto;
  throw std::invalid_argument("unknown length unit '" + text + "' (expected m, mm or auto)");
}

const char* to_string(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre: return "m";
    case LengthUnit::kMillimetre: return "mm";
    case LengthUnit::kAuto: return "auto";
  }
  return "?";
}

double metres_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre: return 1.0;
    case LengthUnit::kMillimetre: return 1e-3;
    case LengthUnit::kAuto: break;
  }
  throw std::invalid_argument("metres_per_unit: LengthUnit::kAuto must be resolved first");
}

}  // namespace gbc
