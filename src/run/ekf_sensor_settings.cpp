#include "ekf_sensor_settings.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::run {
namespace {

constexpr double kPi = 3.14159265358979323846;

// one sample of white noise of density n at period t_s, quantised to lsb
double sample_sigma(double n, double t_s, double lsb) {
  return std::sqrt(n * n / t_s + lsb * lsb / 12.0);
}

}  // namespace

void apply_sensor_settings(const scenario::SensorSpec& sensors, control::SlipEkfConfig* ekf) {
  if (sensors.ideal()) {
    ekf->imu_latency_s = 0.0;
    return;
  }
  const scenario::EncoderSpec& enc = sensors.encoder;
  const scenario::AhrsSpec& ahrs = sensors.ahrs;
  const double t_enc = 1.0 / enc.sample_rate_hz, t_ahrs = 1.0 / ahrs.sample_rate_hz;
  // encoders: a count difference, each end uniform within a count (variance 2 / 12 counts^2)
  const double rad_per_count = 2.0 * kPi / (enc.ppr * enc.quadrature * enc.gear_ratio);
  ekf->encoder_noise_radps = rad_per_count / t_enc * std::sqrt(2.0 / 12.0);
  ekf->gyro_noise_radps = sample_sigma(sensors.gyro.noise_density_radps_per_rthz, t_ahrs,
                                       sensors.gyro.resolution_radps);
  ekf->accel_noise_mps2 = sample_sigma(sensors.accel.noise_density_mps2_per_rthz, t_ahrs,
                                       sensors.accel.resolution_mps2);
  // the gyro's scale-factor state is held (1e-4): with the datasheet's spread (2 sigma,
  // 0.04) the gentle circle diverged (68 m, the filter took the wheels to be spinning);
  // open, see docs/estimator.md
  ekf->initial_gyro_scale_sigma = 1e-4;
  ekf->gyro_bias_walk = std::max(sensors.gyro.bias_walk_radps_per_rts, 1e-6);
  ekf->accel_bias_walk = std::max(sensors.accel.bias_walk_mps2_per_rts, 1e-6);
  ekf->initial_gyro_bias_sigma = std::max(3.0 * sensors.gyro.bias_sigma_radps, 1e-4);
  // the accelerometer's offset plus what the attitude offset and misalignment put of gravity
  ekf->initial_accel_bias_sigma = std::max(
      3.0 *
          std::hypot(sensors.accel.bias_sigma_mps2,
                     9.81 * std::hypot(ahrs.attitude_bias_sigma_rad, ahrs.misalignment_sigma_rad)),
      1e-3);
  ekf->imu_latency_s = ahrs.latency_s + 0.5 * t_ahrs;
  ekf->yaw_noise_rad =
      std::max(std::hypot(ahrs.attitude_noise_rad, ahrs.resolution_rad / std::sqrt(12.0)), 1e-4);
  // the slow yaw error: the magnetometer's residual under its pull, or without one the drift
  // and the random walk over a long correlation time
  if (ahrs.mag_time_constant_s > 0.0) {
    ekf->ahrs_yaw_error_time_s = ahrs.mag_time_constant_s;
    ekf->ahrs_yaw_error_sigma_rad =
        std::max(std::hypot(ahrs.mag_heading_error_rad,
                            ahrs.yaw_drift_sigma_radps * ahrs.mag_time_constant_s),
                 1e-4);
  } else {
    ekf->ahrs_yaw_error_time_s = 600.0;
    ekf->ahrs_yaw_error_sigma_rad = std::max(
        ahrs.yaw_drift_sigma_radps * 600.0 + ahrs.yaw_walk_rad_per_rts * std::sqrt(600.0), 1e-4);
  }
}

}  // namespace wheeltwin::run
