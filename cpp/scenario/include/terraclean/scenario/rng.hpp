#pragma once
/// A small, portable random number generator. Every conversion is written
/// out here, so the same seed gives the same numbers with every compiler and
/// standard library (std::uniform_real_distribution does not).

#include <cstdint>

namespace terraclean::scenario {

/// xoshiro256** by Blackman and Vigna, seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  /// The next 64 random bits.
  std::uint64_t next_u64();
  /// Uniform in [0, 1), with 53 random bits.
  double uniform();
  /// Uniform in [low, high).
  double uniform(double low, double high);
  /// Uniform integer in [0, bound), without modulo bias. bound > 0.
  std::uint64_t below(std::uint64_t bound);

 private:
  std::uint64_t state_[4];
};

}  // namespace terraclean::scenario
