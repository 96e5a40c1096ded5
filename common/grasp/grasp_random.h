#pragma once

#include <cstdint>
#include <random>

namespace gbc {

/// Seeded random draws for grasp synthesis, identical on every platform: std::mt19937_64 is
/// specified bit for bit by the standard, while its distributions are not, so the draws are
/// derived here from the raw 64-bit output.
class GraspRandom {
 public:
  /// @param seed any value; the same seed gives the same sequence.
  explicit GraspRandom(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Uniform integer in [0, n) for n >= 1 (Lemire's multiply-shift with rejection: unbiased).
  std::uint64_t index(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
};

}  // namespace gbc
