// Rolling without slip of the differential drive: body speeds to rim and wheel speeds, body
// force and moment to wheel torques.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Ground speeds [right, left] (m/s) of the two wheel centres under the body speeds
/// eta = [v, w] of P (m/s, rad/s): v +- R w, the speeds at which wheels rolling without slip
/// move their rims.
inline Eigen::Vector2d rim_speeds_mps(const PlatformParams& p,
                                      const Eigen::Vector2d& eta) noexcept {
  return {eta.x() + p.R_m * eta.y(), eta.x() - p.R_m * eta.y()};
}

/// Wheel spin rates [right, left] (rad/s) of wheels rolling without slip under the body
/// speeds eta = [v, w] of P (m/s, rad/s): (v +- R w) / r. The same map turns body
/// accelerations into wheel accelerations.
inline Eigen::Vector2d wheel_speeds_radps(const PlatformParams& p,
                                          const Eigen::Vector2d& eta) noexcept {
  const Eigen::Vector2d rim_mps = rim_speeds_mps(p, eta);
  return {rim_mps.x() / p.r_m, rim_mps.y() / p.r_m};
}

/// Wheel torques [right, left] (N m) whose tyre forces give the body force force_N (N, along
/// the heading) and the yaw moment moment_Nm (N m): r/2 (F +- M/R), the transpose of the
/// wheel-speed map.
inline Eigen::Vector2d wheel_torques_Nm(const PlatformParams& p, double force_N,
                                        double moment_Nm) noexcept {
  return {0.5 * p.r_m * (force_N + moment_Nm / p.R_m), 0.5 * p.r_m * (force_N - moment_Nm / p.R_m)};
}

}  // namespace wheeltwin::control
