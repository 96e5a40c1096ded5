#include "grasp/grasp_random.h"

#include <stdexcept>

namespace gbc {

namespace {
__extension__ typedef unsigned __int128 Uint128;  // GCC/Clang builtin; __extension__ keeps -Wpedantic quiet
}  // namespace

std::uint64_t GraspRandom::index(std::uint64_t n) {
  if (n == 0) throw std::logic_error("GraspRandom::index: empty range");
  Uint128 product = static_cast<Uint128>(engine_()) * n;
  std::uint64_t low = static_cast<std::uint64_t>(product);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      product = static_cast<Uint128>(engine_()) * n;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return static_cast<std::uint64_t>(product >> 64);
}

}  // namespace gbc
