// Body speed and yaw rate from the IMU fused with the encoders, as on the chair (the
// dissertation, ch. 8.3).
#pragma once

#include "wheeltwin/control/elliptic_design.hpp"
#include "wheeltwin/control/iir_filter.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Configuration of a VelocityEstimator.
struct VelocityEstimatorConfig {
  double rate_hz = 200.0;        ///< Sample rate [Hz]; must equal the filters' sample rate.
  int offset_samples = 200;      ///< Samples at rest averaged for the sensor offsets (1 s).
  double dead_band_mps2 = 0.03;  ///< Filtered accelerations below this count as zero [m/s^2].
  double g_mps2 = 9.81;          ///< Gravitational acceleration [m/s^2].
  /// Complementary-filter gain towards the encoder speed [1/s]: 1/gain is the crossover time
  /// constant. 0 integrates the accelerometer alone.
  double encoder_gain_per_s = 2.0;
  EllipticSpec accel_filter{};  ///< Accelerometer low-pass: the dissertation's 10 Hz filter.
  EllipticSpec gyro_filter{3, 20.0, 0.5, 40.0, 200.0};  ///< Gyro low-pass: 20 Hz pass band.
};

/// One estimate.
struct VelocityEstimate {
  double v_mps = 0.0;        ///< Body speed along the heading [m/s].
  double w_radps = 0.0;      ///< Yaw rate about the world vertical [rad/s].
  double a_body_mps2 = 0.0;  ///< Filtered, gravity-compensated body acceleration [m/s^2].
  bool calibrated = false;   ///< False while the offsets are being averaged.
};

/// The chair's speed estimator:
///  1. offsets: the first offset_samples samples, taken at rest, average the accelerometer's
///     bias b = mean(a_xs + g sin(pitch)) and the gyro bias (the dissertation averages the
///     first 200 samples); meanwhile the estimate is the encoder speed and zero yaw rate;
///  2. gravity compensation a_xb = (a_xs - b + g sin(pitch)) / cos(pitch). Pitch is the
///     rotation about the chassis's y axis (left), positive nose down, as Measurements::rpy_rad
///     has it, so gravity puts -g sin(pitch) on the forward specific force; the dissertation
///     writes a_xs - g sin(pitch) with pitch positive nose up;
///  3. the elliptic low-pass (3rd order, 10 Hz pass band, 40 dB, at 200 Hz);
///  4. a dead band on the filtered acceleration (it rejects residual bias and noise, not the
///     signal, which would be lost if the raw noisy samples were dead-banded);
///  5. fusion with the encoder speed v_enc by a complementary filter
///     v' = a_xb + k (v_enc - v): the accelerometer supplies the fast content (wheel slip,
///     quantisation do not reach it), the encoder the slow content (no integration drift);
///     from v_enc to v the transfer is k/(s + k), from a_xb it is 1/(s + k);
///  6. yaw rate (w_y sin(roll) + w_z cos(roll)) / cos(pitch) from the de-biased gyro,
///     low-passed by its own elliptic filter.
/// configure() may fail; reset() and update() never allocate or throw.
class VelocityEstimator {
 public:
  /// Designs the filters. Returns kInvalidParameter for a bad configuration.
  Status configure(const VelocityEstimatorConfig& config) noexcept;
  /// Restarts the offset averaging.
  void reset() noexcept;
  /// One sample: accelerometer x (forward) [m/s^2], AHRS roll and pitch [rad], gyro y and z
  /// [rad/s] in the chassis frame, encoder body speed [m/s]. Non-finite inputs are the
  /// caller's to reject; they would poison the filters until reset().
  const VelocityEstimate& update(double accel_x_mps2, double roll_rad, double pitch_rad,
                                 double gyro_y_radps, double gyro_z_radps,
                                 double v_encoder_mps) noexcept;
  /// The same from one Measurements sample; the encoder speed is r (w_r + w_l) / 2 with the
  /// wheel radius r_m [m].
  const VelocityEstimate& update(const Measurements& meas, double r_m) noexcept;

  const VelocityEstimate& estimate() const noexcept { return est_; }
  /// Accelerometer bias found at start-up [m/s^2] (0 until calibrated).
  double accel_offset_mps2() const noexcept { return accel_offset_; }
  /// Gyro z bias found at start-up [rad/s] (0 until calibrated).
  double gyro_offset_radps() const noexcept { return gyro_offset_; }

 private:
  VelocityEstimatorConfig cfg_{};
  SosFilter accel_lp_, gyro_lp_;
  VelocityEstimate est_{};
  double accel_offset_ = 0.0, gyro_offset_ = 0.0;
  double accel_sum_ = 0.0, gyro_sum_ = 0.0;
  int samples_ = 0;
  double dt_s_ = 0.005;
};

}  // namespace wheeltwin::control
