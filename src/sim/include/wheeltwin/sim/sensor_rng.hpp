// The sensor models' random numbers: a counter-based generator. Every draw is a pure
// function of (run key, stream, counter), so a sensor's k-th sample is the same whatever
// else ran before it, on any thread count and platform (std:: distributions are
// implementation-defined; these transforms are our own).
#pragma once

#include <cstdint>

#include "wheeltwin/common/random_bits.hpp"

namespace wheeltwin::sim {

/// Draws keyed by stream and counter; copyable, stateless between calls.
class CounterRng {
 public:
  explicit CounterRng(std::uint64_t key = 0) noexcept : key_(mix(key ^ 0x5E750C0FFEE5EEDull)) {}

  /// 64 random bits of (stream, counter): two rounds of the SplitMix64 finaliser.
  std::uint64_t bits(std::uint64_t stream, std::uint64_t counter) const noexcept {
    return mix(mix(key_ ^ (common::kSplitMix64Increment * (stream + 1))) + counter);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01(std::uint64_t stream, std::uint64_t counter) const noexcept {
    return common::uniform01_from_bits(bits(stream, counter));
  }
  /// Standard normal (Box-Muller on the counter's two halves 2c and 2c + 1).
  double normal(std::uint64_t stream, std::uint64_t counter) const noexcept {
    const double u1 = 1.0 - uniform01(stream, 2 * counter);  // (0, 1]
    const double u2 = uniform01(stream, 2 * counter + 1);
    return common::box_muller(u1, u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) noexcept {
    return common::splitmix64_finalise(z + common::kSplitMix64Increment);
  }
  std::uint64_t key_;
};

/// The random streams of the sensor chain (each axis or sensor adds its index).
enum SensorStream : std::uint64_t {
  kStreamEncoderPhase = 0,       // + wheel
  kStreamGyroNoise = 10,         // + axis
  kStreamGyroBias = 20,          // + axis
  kStreamGyroWalk = 30,          // + axis
  kStreamGyroScale = 40,         // + axis
  kStreamAccelNoise = 50,        // + axis
  kStreamAccelBias = 60,         // + axis
  kStreamAccelWalk = 70,         // + axis
  kStreamAccelScale = 80,        // + axis
  kStreamMisalignment = 90,      // + axis
  kStreamAttitudeNoise = 100,    // + axis
  kStreamAttitudeBias = 110,     // + axis
  kStreamYawDrift = 120,         //
  kStreamYawWalk = 121,          //
  kStreamMagPhase = 122,         //
  kStreamRangeNoise = 130,       // + sensor
  kStreamRangeDropout = 140,     // + sensor
  kStreamRangePhase = 150,       // + sensor
  kStreamTemperatureBias = 160,  // + motor
  kStreamTemperatureNoise = 170  // + motor
};

/// Rounds x to a multiple of lsb (lsb <= 0: unchanged).
inline double quantise(double x, double lsb) noexcept {
  return lsb > 0.0 ? std::round(x / lsb) * lsb : x;
}

}  // namespace wheeltwin::sim
