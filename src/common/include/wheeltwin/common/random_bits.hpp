// The transforms behind every random stream of the twin: the SplitMix64 finaliser, uniform
// doubles from 53 bits and the Box-Muller normal. They are our own, not std:: distributions
// (which are implementation-defined), so draws are identical on every platform and library.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace wheeltwin::common {

/// The SplitMix64 output function of the state z (after the golden-ratio increment).
constexpr std::uint64_t splitmix64_finalise(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// The golden-ratio increment of SplitMix64.
inline constexpr std::uint64_t kSplitMix64Increment = 0x9E3779B97F4A7C15ull;

/// Uniform in [0, 1) from the top 53 of 64 random bits.
constexpr double uniform01_from_bits(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// A standard normal from two uniforms, u1 in (0, 1] and u2 in [0, 1) (Box-Muller, cosine
/// branch).
inline double box_muller(double u1, double u2) noexcept {
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace wheeltwin::common
