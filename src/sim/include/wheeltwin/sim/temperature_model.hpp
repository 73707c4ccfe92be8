// The motor temperature sensors as the sub-controller reads them: the true temperature plus
// a constant offset per sensor (its accuracy), white noise per ADC sample and the ADC's
// resolution. A reading is a pure function of the sample index, so reading twice in one
// sample period gives the same value.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "wheeltwin/scenario/sensor_spec.hpp"
#include "wheeltwin/sim/sensor_rng.hpp"

namespace wheeltwin::sim {

/// Two sensors [right, left]. Never allocates.
class TemperatureModel {
 public:
  /// Set-up: parameters and the run's random key.
  void configure(const scenario::TemperatureSpec& p, const CounterRng& rng) noexcept {
    p_ = p;
    rng_ = rng;
  }
  /// Draws each sensor's offset.
  void reset() noexcept {
    for (int i = 0; i < 2; ++i)
      offset_C_[i] = p_.offset_sigma_C * rng_.normal(kStreamTemperatureBias + i, 0);
  }
  /// Reading of sensor i at t_s [s] of a motor at true_C [deg C].
  double read(int i, double true_C, double t_s) const noexcept {
    const auto k =
        static_cast<std::uint64_t>(std::floor(std::max(0.0, t_s) * p_.sample_rate_hz + 1e-6));
    const double v =
        true_C + offset_C_[i] + p_.noise_C * rng_.normal(kStreamTemperatureNoise + i, k);
    return quantise(v, p_.resolution_C);
  }

 private:
  scenario::TemperatureSpec p_{};
  CounterRng rng_;
  std::array<double, 2> offset_C_{};
};

}  // namespace wheeltwin::sim
