// The drive encoders as the chair reads them: incremental encoders on the motor shafts,
// counted in quadrature (integer counts per wheel), latched at the sample rate; the speed is
// the count difference of the last period over the period, as the sub-controller computes it,
// so a reading is always a whole number of counts per period.
#pragma once

#include <array>
#include <cstdint>

#include "wheeltwin/scenario/sensor_spec.hpp"
#include "wheeltwin/sim/sensor_rng.hpp"

namespace wheeltwin::sim {

/// Two encoders [right, left]. Never allocates.
class EncoderModel {
 public:
  /// Set-up: parameters, the physics timestep [s] and the run's random key.
  void configure(const scenario::EncoderSpec& p, double dt_s, const CounterRng& rng) noexcept;
  /// Counters zeroed at the wheel angles wheel_rad [rad] (power-up), speeds zero.
  void reset(const double wheel_rad[2]) noexcept;
  /// True when the counts are latched at the end of physics step `step` (0-based).
  bool latches_after(long step) const noexcept { return (step + 1) % period_steps_ == 0; }
  /// Latches the counts of the wheel angles wheel_rad [rad].
  void latch(const double wheel_rad[2]) noexcept;

  /// Latched count of wheel i since reset [counts].
  std::int64_t count(int i) const noexcept { return count_[i]; }
  /// Wheel angle of the latched count [rad].
  double angle_rad(int i) const noexcept { return static_cast<double>(count_[i]) * rad_per_count_; }
  /// Count difference of the last period over the period [rad/s].
  double speed_radps(int i) const noexcept {
    return static_cast<double>(count_[i] - prev_[i]) * rad_per_count_ / period_s_;
  }
  /// Wheel angle of one count [rad]: 2 pi / (ppr x quadrature x gear ratio).
  double rad_per_count() const noexcept { return rad_per_count_; }
  /// The speed's sample period, a whole number of physics steps [s].
  double period_s() const noexcept { return period_s_; }

 private:
  std::int64_t raw(int i, double wheel_rad) const noexcept;

  double counts_per_rad_ = 0.0, rad_per_count_ = 1.0;
  long period_steps_ = 1;
  double period_s_ = 1.0;
  std::array<double, 2> phase_{};        // position of the code disc's edges, in counts
  std::array<std::int64_t, 2> zero_{};   // raw count at power-up
  std::array<std::int64_t, 2> count_{};  // latched counts
  std::array<std::int64_t, 2> prev_{};   // the previous latch
  CounterRng rng_;
};

}  // namespace wheeltwin::sim
