#pragma once

#include <array>
#include <cstdint>

namespace gbc {

/// Seeded random draws for grasp synthesis, identical on every platform: xoshiro256** (Blackman
/// and Vigna, "Scrambled linear pseudorandom number generators", ACM TOMS 2021) with its state
/// filled by splitmix64 from the seed, both specified bit for bit, and the draws derived here
/// from the raw 64-bit output (std's distributions are not specified bit for bit). Chosen over
/// std::mt19937_64 because the planner seeds one generator per call: mt19937_64 fills and then
/// regenerates a 312-word state before its first output (~2.5 us, a quarter of a short planner
/// call), xoshiro256** has 4 words.
class GraspRandom {
 public:
  /// @param seed any value; the same seed gives the same sequence.
  explicit GraspRandom(std::uint64_t seed);

  /// The next raw 64-bit output.
  std::uint64_t next();

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform integer in [0, n) for n >= 1 (Lemire's multiply-shift with rejection: unbiased).
  std::uint64_t index(std::uint64_t n);

 private:
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace gbc
