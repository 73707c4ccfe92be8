// Turning on the spot: v = 0, the heading follows a jerk-limited rest-to-rest profile.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/trajectory/speed_profile.hpp"

namespace wheeltwin::control {

/// Default limits of a turn on the spot: 0.8 rad/s (about 45 deg/s), 1.0 rad/s^2, 3.0 rad/s^3.
inline MotionLimits default_turn_limits() {
  return MotionLimits{0.8, 1.0, 3.0};
}

/// Turns P on the spot by angle_rad (either sign) from start_pose, from rest to rest, with
/// |w| <= v_max [rad/s], |w_dot| <= a_max [rad/s^2] and |w_ddot| <= j_max [rad/s^3].
class TurnOnSpotTrajectory final : public ReferenceTrajectory {
 public:
  /// Errors: a zero or non-finite angle, a non-positive limit (segment -1).
  static TrajectoryResult<TurnOnSpotTrajectory> plan(const Eigen::Vector3d& start_pose,
                                                     double angle_rad, const MotionLimits& limits);

  /// Reference at t_s [s]; holds the start pose before 0 and the end pose after the turn.
  Reference at(double t_s) const noexcept override;
  /// Time the turn takes [s].
  double duration_s() const noexcept override { return profile_.duration_s(); }

 private:
  TurnOnSpotTrajectory(const Eigen::Vector3d& start, double sign, SpeedProfile profile)
      : start_(start), sign_(sign), profile_(std::move(profile)) {}

  Eigen::Vector3d start_;
  double sign_;
  SpeedProfile profile_;
};

}  // namespace wheeltwin::control
