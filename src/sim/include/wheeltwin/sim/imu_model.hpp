// The UM6-class AHRS as the chair's main controller reads it: rate gyro and accelerometer
// with white noise, a constant bias per run, a bias random walk, scale errors, the unit's
// mounting misalignment, quantisation and saturation; roll and pitch with offsets and noise;
// yaw relative to the start heading with a drift, a random walk and (with the magnetometer)
// a pull towards a heading-dependent magnetic residual. Sampled at the AHRS's rate, each
// sample reaching the controller latency_s later.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "wheeltwin/scenario/sensor_spec.hpp"
#include "wheeltwin/sim/sensor_rng.hpp"

namespace wheeltwin::sim {

/// One AHRS output sample.
struct ImuSample {
  double t_s = 0.0;                                      ///< Instant sampled [s].
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();  ///< Rates, sensor axes [rad/s].
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();  ///< Specific force [m/s^2].
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();     ///< Roll, pitch, relative yaw [rad].
};

/// Most samples in flight: ahrs.latency_s x ahrs.sample_rate_hz (at most 0.1 s x 1000 Hz)
/// plus the newest two.
inline constexpr int kImuHistory = 128;

/// The AHRS. Never allocates.
class ImuModel {
 public:
  /// Set-up: parameters, the physics timestep [s], the world's gravity vector [m/s^2] (the
  /// AHRS's roll and pitch are measured against it: a uniform road slope tilts gravity) and
  /// the run's random key.
  void configure(const scenario::GyroSpec& gyro, const scenario::AccelSpec& accel,
                 const scenario::AhrsSpec& ahrs, double dt_s, const mjtNum gravity[3],
                 const CounterRng& rng) noexcept;
  /// Draws the run's constants and takes the first sample at t = 0 from the site's ideal
  /// gyro [rad/s], accelerometer [m/s^2] and world-from-site quaternion (w, x, y, z).
  void reset(const mjtNum* gyro, const mjtNum* accel, const mjtNum* quat) noexcept;
  /// True when physics step `step` (0-based) starts at a sample instant.
  bool samples_at(long step) const noexcept { return step % period_steps_ == 0; }
  /// One sample at t_s [s] of the site's ideal values.
  void sample(double t_s, const mjtNum* gyro, const mjtNum* accel, const mjtNum* quat) noexcept;
  /// The newest sample that has reached the controller by t_s [s] (before any has: the first).
  const ImuSample& read(double t_s) const noexcept;

  /// The sample period, a whole number of physics steps [s].
  double period_s() const noexcept { return period_s_; }
  /// This run's constant gyro and accelerometer biases (sensor axes).
  const Eigen::Vector3d& gyro_bias0() const noexcept { return gyro_bias0_; }
  const Eigen::Vector3d& accel_bias0() const noexcept { return accel_bias0_; }
  /// This run's constant yaw drift rate [rad/s].
  double yaw_drift_radps() const noexcept { return yaw_drift_radps_; }

 private:
  void take(double t_s, const mjtNum* gyro, const mjtNum* accel, const mjtNum* quat) noexcept;

  mjtNum gravity_[3] = {0.0, 0.0, -9.81};
  scenario::GyroSpec g_{};
  scenario::AccelSpec a_{};
  scenario::AhrsSpec h_{};
  CounterRng rng_;
  long period_steps_ = 1;
  double period_s_ = 1.0, latency_s_ = 0.0;
  double gyro_sd_ = 0.0, accel_sd_ = 0.0;      // white noise per sample
  double gyro_walk_ = 0.0, accel_walk_ = 0.0;  // bias step per sample
  double yaw_walk_ = 0.0, mag_gain_ = 0.0;     // yaw step per sample, mag pull per sample
  // run constants
  Eigen::Matrix3d site_from_sensor_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gyro_scale_ = Eigen::Vector3d::Ones(), accel_scale_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d gyro_bias0_ = Eigen::Vector3d::Zero(), accel_bias0_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d attitude_bias_ = Eigen::Vector2d::Zero();
  double yaw_drift_radps_ = 0.0, mag_phase_rad_ = 0.0, yaw0_rad_ = 0.0, yaw_err0_rad_ = 0.0;
  // state
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), accel_bias_ = Eigen::Vector3d::Zero();
  double yaw_err_rad_ = 0.0;
  std::uint64_t index_ = 0;  // samples taken, the noise counter
  std::array<ImuSample, kImuHistory> ring_{};
};

}  // namespace wheeltwin::sim
