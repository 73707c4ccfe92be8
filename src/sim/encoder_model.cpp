#include "wheeltwin/sim/encoder_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wheeltwin::sim {

void EncoderModel::configure(const scenario::EncoderSpec& p, double dt_s,
                             const CounterRng& rng) noexcept {
  counts_per_rad_ = p.ppr * p.quadrature * p.gear_ratio / (2.0 * std::numbers::pi);
  rad_per_count_ = 1.0 / counts_per_rad_;
  period_steps_ = std::max(1L, std::lround(1.0 / (p.sample_rate_hz * dt_s)));
  period_s_ = static_cast<double>(period_steps_) * dt_s;
  rng_ = rng;
}

std::int64_t EncoderModel::raw(int i, double wheel_rad) const noexcept {
  return static_cast<std::int64_t>(std::floor(wheel_rad * counts_per_rad_ + phase_[i]));
}

void EncoderModel::reset(const double wheel_rad[2]) noexcept {
  for (int i = 0; i < 2; ++i) {
    phase_[i] = rng_.uniform01(kStreamEncoderPhase + i, 0);
    zero_[i] = raw(i, wheel_rad[i]);
    count_[i] = prev_[i] = 0;
  }
}

void EncoderModel::latch(const double wheel_rad[2]) noexcept {
  for (int i = 0; i < 2; ++i) {
    prev_[i] = count_[i];
    count_[i] = raw(i, wheel_rad[i]) - zero_[i];
  }
}

}  // namespace wheeltwin::sim
