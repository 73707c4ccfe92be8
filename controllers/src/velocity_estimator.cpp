#include "wheeltwin/control/velocity_estimator.hpp"

#include <cmath>

namespace wheeltwin::control {

Status VelocityEstimator::configure(const VelocityEstimatorConfig& config) noexcept {
  const bool ok = std::isfinite(config.rate_hz) && config.rate_hz > 0.0 &&
                  config.offset_samples >= 1 && std::isfinite(config.dead_band_mps2) &&
                  config.dead_band_mps2 >= 0.0 && std::isfinite(config.encoder_gain_per_s) &&
                  config.encoder_gain_per_s >= 0.0 &&
                  config.encoder_gain_per_s * (1.0 / config.rate_hz) < 1.0 &&
                  config.accel_filter.sample_rate_hz == config.rate_hz &&
                  config.gyro_filter.sample_rate_hz == config.rate_hz;
  if (!ok) return Status::kInvalidParameter;
  EllipticLowpass accel, gyro;
  if (design_elliptic_lowpass(config.accel_filter, &accel) != Status::kOk ||
      design_elliptic_lowpass(config.gyro_filter, &gyro) != Status::kOk) {
    return Status::kInvalidParameter;
  }
  cfg_ = config;
  accel_lp_ = accel.filter;
  gyro_lp_ = gyro.filter;
  dt_s_ = 1.0 / config.rate_hz;
  reset();
  return Status::kOk;
}

void VelocityEstimator::reset() noexcept {
  est_ = VelocityEstimate{};
  accel_offset_ = gyro_offset_ = 0.0;
  accel_sum_ = gyro_sum_ = 0.0;
  samples_ = 0;
  accel_lp_.reset(0.0);
  gyro_lp_.reset(0.0);
}

const VelocityEstimate& VelocityEstimator::update(double accel_x_mps2, double roll_rad,
                                                  double pitch_rad, double gyro_y_radps,
                                                  double gyro_z_radps,
                                                  double v_encoder_mps) noexcept {
  // gravity's share of the forward specific force (pitch positive nose down)
  const double gravity = -cfg_.g_mps2 * std::sin(pitch_rad);
  const double cos_pitch = std::cos(pitch_rad);
  const double yaw_rate_raw =
      (gyro_y_radps * std::sin(roll_rad) + gyro_z_radps * std::cos(roll_rad)) / cos_pitch;

  // offsets: average at rest, trust the encoder meanwhile
  if (samples_ < cfg_.offset_samples) {
    accel_sum_ += accel_x_mps2 - gravity;
    gyro_sum_ += yaw_rate_raw;
    ++samples_;
    if (samples_ == cfg_.offset_samples) {
      accel_offset_ = accel_sum_ / samples_;
      gyro_offset_ = gyro_sum_ / samples_;
      est_.calibrated = true;
    }
    est_.v_mps = v_encoder_mps;
    est_.w_radps = 0.0;
    est_.a_body_mps2 = 0.0;
    return est_;
  }

  // gravity compensation, low-pass, dead band
  const double a_xb = (accel_x_mps2 - accel_offset_ - gravity) / cos_pitch;
  double a = accel_lp_.step(a_xb);
  if (std::abs(a) < cfg_.dead_band_mps2) a = 0.0;
  est_.a_body_mps2 = a;

  // complementary fusion with the encoder speed
  est_.v_mps += dt_s_ * (a + cfg_.encoder_gain_per_s * (v_encoder_mps - est_.v_mps));

  // yaw rate: de-biased, low-passed
  est_.w_radps = gyro_lp_.step(yaw_rate_raw - gyro_offset_);
  return est_;
}

const VelocityEstimate& VelocityEstimator::update(const Measurements& meas, double r_m) noexcept {
  const double v_enc = 0.5 * r_m * (meas.wheel_speed_radps.x() + meas.wheel_speed_radps.y());
  return update(meas.accel_body_mps2.x(), meas.rpy_rad.x(), meas.rpy_rad.y(),
                meas.gyro_body_radps.y(), meas.gyro_body_radps.z(), v_enc);
}

}  // namespace wheeltwin::control
