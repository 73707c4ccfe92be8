// Tracking error of the axle midpoint P in the platform frame (the dissertation, ch. 4).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace wheeltwin::control {

/// Wraps an angle to (-pi, pi] [rad].
inline double wrap_angle(double a_rad) noexcept {
  const double two_pi = 2.0 * M_PI;
  double w = std::fmod(a_rad + M_PI, two_pi);
  if (w <= 0.0) w += two_pi;
  return w - M_PI;
}

/// Error [e_x, e_y, e_th] of pose (x, y, th) against reference pose (x_r, y_r, th_r),
/// expressed in the platform frame; e_th wrapped to (-pi, pi].
inline Eigen::Vector3d tracking_error(const Eigen::Vector3d& pose,
                                      const Eigen::Vector3d& pose_ref) noexcept {
  const double c = std::cos(pose.z());
  const double s = std::sin(pose.z());
  const double dx = pose_ref.x() - pose.x();
  const double dy = pose_ref.y() - pose.y();
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(pose_ref.z() - pose.z())};
}

}  // namespace wheeltwin::control
