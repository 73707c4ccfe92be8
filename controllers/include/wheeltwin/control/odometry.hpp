// Dead reckoning of the axle midpoint P from the wheel encoders and the AHRS yaw, as the
// chair's main controller does it (the dissertation, ch. 8).
#pragma once

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Integrates the pose of P: speeds from the encoders, heading from the AHRS yaw (relative
/// to the start heading) added to the known start heading. Across a gap (restart()) the
/// distance comes from the encoder angles' increments since the last update, so the motion
/// the chair made while no period was accepted (coasting, braking) is kept.
class Odometry {
 public:
  /// Sets the geometry used to turn wheel speeds into body speeds.
  void configure(const PlatformParams& platform) noexcept { platform_ = platform; }
  /// Starts integrating from pose_P (x [m], y [m], th [rad]) at time t_s [s].
  void reset(const Eigen::Vector3d& pose_P, double t_s) noexcept;
  /// Goes on from the current estimate at time t_s [s] after a gap, keeping the start heading
  /// the AHRS yaw is relative to; the next update bridges the gap with the encoder angles.
  void restart(double t_s) noexcept;
  /// Advances to the measurement's time and returns the estimate. Never allocates.
  const PlantState& update(const Measurements& meas) noexcept;
  /// The same with the body speed v_mps [m/s] from elsewhere (an estimator that sees wheel
  /// slip) instead of the encoders; eta is then [v_mps, encoder yaw rate].
  const PlantState& update(const Measurements& meas, double v_mps) noexcept;
  /// The same with the heading too from elsewhere: heading_rad [rad] relative to the start
  /// heading, as the AHRS yaw is (an estimator that fuses the gyro with the AHRS yaw).
  const PlantState& update(const Measurements& meas, double v_mps, double heading_rad) noexcept;
  const PlantState& state() const noexcept { return state_; }

 private:
  PlatformParams platform_{};
  PlantState state_{};
  double start_heading_rad_ = 0.0;
  double last_t_s_ = 0.0;
  Eigen::Vector2d last_angle_rad_ = Eigen::Vector2d::Zero();  // encoders at the last update
  bool have_angles_ = false;                                  // last_angle_rad_ is a reading
  bool bridge_ = false;                                       // the next update follows a gap
};

}  // namespace wheeltwin::control
