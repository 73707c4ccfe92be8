#include "wheeltwin/sim/imu_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/model/chassis_state.hpp"

namespace wheeltwin::sim {
namespace {

double saturate(double x, double limit) noexcept {
  return std::clamp(x, -limit, limit);
}

}  // namespace

void ImuModel::configure(const scenario::GyroSpec& gyro, const scenario::AccelSpec& accel,
                         const scenario::AhrsSpec& ahrs, double dt_s, const mjtNum gravity[3],
                         const CounterRng& rng) noexcept {
  for (int k = 0; k < 3; ++k) gravity_[k] = gravity[k];
  g_ = gyro;
  a_ = accel;
  h_ = ahrs;
  rng_ = rng;
  period_steps_ = std::max(1L, std::lround(1.0 / (ahrs.sample_rate_hz * dt_s)));
  period_s_ = static_cast<double>(period_steps_) * dt_s;
  // a sample is read off the step that starts at its instant: one step at least
  latency_s_ = std::max(ahrs.latency_s, dt_s);
  // white noise of density N sampled every T: sigma N / sqrt(T); random walks K sqrt(T)
  const double rt = std::sqrt(period_s_);
  gyro_sd_ = gyro.noise_density_radps_per_rthz / rt;
  accel_sd_ = accel.noise_density_mps2_per_rthz / rt;
  gyro_walk_ = gyro.bias_walk_radps_per_rts * rt;
  accel_walk_ = accel.bias_walk_mps2_per_rts * rt;
  yaw_walk_ = ahrs.yaw_walk_rad_per_rts * rt;
  mag_gain_ =
      ahrs.mag_time_constant_s > 0.0 ? 1.0 - std::exp(-period_s_ / ahrs.mag_time_constant_s) : 0.0;
}

void ImuModel::reset(const mjtNum* gyro, const mjtNum* accel, const mjtNum* quat) noexcept {
  // the run's constants, counter 0 of their streams
  Eigen::Vector3d mis;
  for (int k = 0; k < 3; ++k) {
    mis[k] = h_.misalignment_sigma_rad * rng_.normal(kStreamMisalignment + k, 0);
    gyro_scale_[k] = 1.0 + g_.scale_sigma * rng_.normal(kStreamGyroScale + k, 0);
    accel_scale_[k] = 1.0 + a_.scale_sigma * rng_.normal(kStreamAccelScale + k, 0);
    gyro_bias0_[k] = g_.bias_sigma_radps * rng_.normal(kStreamGyroBias + k, 0);
    accel_bias0_[k] = a_.bias_sigma_mps2 * rng_.normal(kStreamAccelBias + k, 0);
  }
  const double angle = mis.norm();
  site_from_sensor_ = angle > 0.0 ? Eigen::AngleAxisd(angle, mis / angle).toRotationMatrix()
                                  : Eigen::Matrix3d::Identity();
  for (int k = 0; k < 2; ++k)
    attitude_bias_[k] = h_.attitude_bias_sigma_rad * rng_.normal(kStreamAttitudeBias + k, 0);
  yaw_drift_radps_ = h_.yaw_drift_sigma_radps * rng_.normal(kStreamYawDrift, 0);
  mag_phase_rad_ = 2.0 * std::numbers::pi * rng_.uniform01(kStreamMagPhase, 0);
  gyro_bias_ = gyro_bias0_;
  accel_bias_ = accel_bias0_;
  index_ = 0;
  // the start heading: the AHRS's yaw error has settled on the magnetic residual there
  yaw0_rad_ = 0.0;
  yaw_err_rad_ = yaw_err0_rad_ = 0.0;
  take(0.0, gyro, accel, quat);
  yaw0_rad_ = ring_[0].rpy_rad.z();
  yaw_err_rad_ = yaw_err0_rad_ = h_.mag_heading_error_rad * std::sin(yaw0_rad_ + mag_phase_rad_);
  take(0.0, gyro, accel, quat);
  index_ = 1;
}

void ImuModel::sample(double t_s, const mjtNum* gyro, const mjtNum* accel,
                      const mjtNum* quat) noexcept {
  for (int k = 0; k < 3; ++k) {
    gyro_bias_[k] += gyro_walk_ * rng_.normal(kStreamGyroWalk + k, index_);
    accel_bias_[k] += accel_walk_ * rng_.normal(kStreamAccelWalk + k, index_);
  }
  take(t_s, gyro, accel, quat);
  ++index_;
}

void ImuModel::take(double t_s, const mjtNum* gyro, const mjtNum* accel,
                    const mjtNum* quat) noexcept {
  ImuSample& s = ring_[index_ % kImuHistory];
  s.t_s = t_s;
  const Eigen::Matrix3d sensor_from_site = site_from_sensor_.transpose();
  const Eigen::Vector3d w = sensor_from_site * Eigen::Vector3d(gyro[0], gyro[1], gyro[2]);
  const Eigen::Vector3d f = sensor_from_site * Eigen::Vector3d(accel[0], accel[1], accel[2]);
  for (int k = 0; k < 3; ++k) {
    const double wk = gyro_scale_[k] * w[k] + gyro_bias_[k] +
                      gyro_sd_ * rng_.normal(kStreamGyroNoise + k, index_);
    const double fk = accel_scale_[k] * f[k] + accel_bias_[k] +
                      accel_sd_ * rng_.normal(kStreamAccelNoise + k, index_);
    s.gyro_radps[k] = quantise(saturate(wk, g_.range_radps), g_.resolution_radps);
    s.accel_mps2[k] = quantise(saturate(fk, a_.range_mps2), a_.resolution_mps2);
  }

  // attitude of the sensor's axes: world-from-site times site-from-sensor
  const Eigen::Quaterniond q_ws(quat[0], quat[1], quat[2], quat[3]);
  const Eigen::Quaterniond q(q_ws.normalized().toRotationMatrix() * site_from_sensor_);
  const mjtNum qa[4] = {q.w(), q.x(), q.y(), q.z()};
  double rpy[3];
  model::quat_to_rpy(qa, rpy);
  // roll and pitch against gravity, which a uniform slope tilts; yaw as the magnetometer sees it
  model::quat_to_gravity_roll_pitch(qa, gravity_, rpy);
  if (index_ > 0) {
    yaw_err_rad_ += yaw_drift_radps_ * period_s_ + yaw_walk_ * rng_.normal(kStreamYawWalk, index_);
    const double residual = h_.mag_heading_error_rad * std::sin(rpy[2] + mag_phase_rad_);
    yaw_err_rad_ += mag_gain_ * (residual - yaw_err_rad_);
  }
  for (int k = 0; k < 2; ++k) {
    const double v = rpy[k] + attitude_bias_[k] +
                     h_.attitude_noise_rad * rng_.normal(kStreamAttitudeNoise + k, index_);
    s.rpy_rad[k] = quantise(v, h_.resolution_rad);
  }
  const double yaw = rpy[2] - yaw0_rad_ + yaw_err_rad_ - yaw_err0_rad_ +
                     h_.attitude_noise_rad * rng_.normal(kStreamAttitudeNoise + 2, index_);
  s.rpy_rad[2] = quantise(control::wrap_angle(yaw), h_.resolution_rad);
}

const ImuSample& ImuModel::read(double t_s) const noexcept {
  // newest first; index_ samples written, at most kImuHistory kept
  const std::uint64_t kept = std::min<std::uint64_t>(index_, kImuHistory);
  for (std::uint64_t back = 0; back < kept; ++back) {
    const ImuSample& s = ring_[(index_ - 1 - back) % kImuHistory];
    if (s.t_s + latency_s_ <= t_s + 1e-9) return s;
  }
  return ring_[(index_ - kept) % kImuHistory];
}

}  // namespace wheeltwin::sim
