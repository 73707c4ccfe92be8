#include "wheeltwin/control/odometry.hpp"

#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::control {

void Odometry::reset(const Eigen::Vector3d& pose_P, double t_s) noexcept {
  state_ = PlantState{};
  state_.pose_P = pose_P;
  start_heading_rad_ = pose_P.z();
  last_t_s_ = t_s;
  have_angles_ = false;
  bridge_ = false;
}

void Odometry::restart(double t_s) noexcept {
  last_t_s_ = t_s;
  bridge_ = have_angles_;
}

const PlantState& Odometry::update(const Measurements& meas) noexcept {
  const Eigen::Vector2d& w = meas.wheel_speed_radps;
  return update(meas, 0.5 * platform_.r_m * (w.x() + w.y()));
}

const PlantState& Odometry::update(const Measurements& meas, double v) noexcept {
  return update(meas, v, meas.rpy_rad.z());
}

const PlantState& Odometry::update(const Measurements& meas, double v, double heading) noexcept {
  const double dt = meas.t_s - last_t_s_;
  last_t_s_ = meas.t_s;
  const Eigen::Vector2d& w = meas.wheel_speed_radps;
  const double yaw_rate = 0.5 * platform_.r_m * (w.x() - w.y()) / platform_.R_m;

  // distance: speed x period, or after a gap what the encoders counted since the last update
  double ds = v * dt;
  if (bridge_ && meas.wheel_angle_rad.allFinite()) {
    ds = 0.5 * platform_.r_m * (meas.wheel_angle_rad - last_angle_rad_).sum();
  }
  bridge_ = false;
  have_angles_ = meas.wheel_angle_rad.allFinite();
  if (have_angles_) last_angle_rad_ = meas.wheel_angle_rad;

  // position: midpoint heading over the period, heading itself from the AHRS (or the estimator)
  const double th_prev = state_.pose_P.z();
  const double th_now = start_heading_rad_ + heading;
  const double th_mid = th_prev + 0.5 * wrap_angle(th_now - th_prev);
  state_.pose_P.x() += ds * std::cos(th_mid);
  state_.pose_P.y() += ds * std::sin(th_mid);
  state_.pose_P.z() = th_prev + wrap_angle(th_now - th_prev);
  state_.eta = {v, yaw_rate};
  state_.wheel_speed_radps = w;
  return state_;
}

}  // namespace wheeltwin::control
