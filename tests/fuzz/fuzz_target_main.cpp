// libFuzzer entry of one fuzz target; GBC_FUZZ_TARGET is its name ("mesh_obj", ...), set by
// tests/fuzz/clang/CMakeLists.txt, one executable fuzz_<name> per target.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry_points.h"

namespace {
const gbc::fuzz::Target kTarget = gbc::fuzz::target_from_name(GBC_FUZZ_TARGET);
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gbc::fuzz::run_input(kTarget, data, size);
  return 0;
}
