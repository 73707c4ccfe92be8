// The sensor models' random numbers: a counter-based generator. Every draw is a pure
// function of (run key, stream, counter), so a sensor's k-th sample is the same whatever
// else ran before it, on any thread count and platform (std:: distributions are
// implementation-defined; these transforms are our own).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace wheeltwin::sim {

/// Draws keyed by stream and counter; copyable, stateless between calls.
class CounterRng {
 public:
  explicit CounterRng(std::uint64_t key = 0) noexcept : key_(mix(key ^ 0x5E750C0FFEE5EEDull)) {}

  /// 64 random bits of (stream, counter): two rounds of the SplitMix64 finaliser.
  std::uint64_t bits(std::uint64_t stream, std::uint64_t counter) const noexcept {
    return mix(mix(key_ ^ (0x9E3779B97F4A7C15ull * (stream + 1))) + counter);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01(std::uint64_t stream, std::uint64_t counter) const noexcept {
    return static_cast<double>(bits(stream, counter) >> 11) * 0x1.0p-53;
  }
  /// Standard normal (Box-Muller on the counter's two halves 2c and 2c + 1).
  double normal(std::uint64_t stream, std::uint64_t counter) const noexcept {
    const double u1 = 1.0 - uniform01(stream, 2 * counter);  // (0, 1]
    const double u2 = uniform01(stream, 2 * counter + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) noexcept {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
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
