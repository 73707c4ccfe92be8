// A portable deterministic random source for Monte Carlo samples and faults: SplitMix64 with
// the common transforms, so samples are identical on every platform and library.
#pragma once

#include <cstdint>

#include "wheeltwin/common/random_bits.hpp"

namespace wheeltwin::common {

/// The random stream of one Monte Carlo sample, from the study's seed and the sample index.
class Sampler {
 public:
  Sampler(std::uint64_t seed, std::uint64_t sample_index) noexcept
      : state_(seed ^ (0xD1B54A32D192ED03ull * (sample_index + 1))) {}

  /// Next 64 random bits.
  std::uint64_t bits() noexcept { return splitmix64_finalise(state_ += kSplitMix64Increment); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() noexcept { return uniform01_from_bits(bits()); }
  /// Standard normal (Box-Muller, one value per call).
  double normal() noexcept {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return box_muller(u1, u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace wheeltwin::common
