// A portable deterministic random source for Monte Carlo samples: SplitMix64 with our own
// uniform and normal transforms, so samples are identical on every platform and library
// (std:: distributions are implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace wheeltwin::batch {

/// The random stream of one Monte Carlo sample, from the study's seed and the sample index.
class Sampler {
 public:
  Sampler(std::uint64_t seed, std::uint64_t sample_index) noexcept
      : state_(seed ^ (0xD1B54A32D192ED03ull * (sample_index + 1))) {}

  /// Next 64 random bits.
  std::uint64_t bits() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() noexcept { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box-Muller, one value per call).
  double normal() noexcept {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace wheeltwin::batch
