// Rolling without slip of the differential drive: body speeds to wheel speeds.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Wheel spin rates [right, left] (rad/s) of wheels rolling without slip under the body
/// speeds eta = [v, w] of P (m/s, rad/s): (v +- R w) / r. The same map turns body
/// accelerations into wheel accelerations.
inline Eigen::Vector2d wheel_speeds_radps(const PlatformParams& p,
                                          const Eigen::Vector2d& eta) noexcept {
  return {(eta.x() + p.R_m * eta.y()) / p.r_m, (eta.x() - p.R_m * eta.y()) / p.r_m};
}

}  // namespace wheeltwin::control
