// Normal loads of the chair's ground contacts from MuJoCo's contact solve: the drive wheels,
// the swivel casters and the anti-tip rollers. What wheel lift and the stability tests read.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "wheeltwin/model/chair_model.hpp"

namespace wheeltwin::sim {

/// Ground wheels in the order of WheelLoads::wheel_N: drive right, drive left, caster right,
/// caster left.
inline constexpr int kGroundWheels = 4;

/// Normal contact forces of one instant, summed over every contact of the geom with the world
/// (floor, ramps, obstacles) [N]; 0 for a geom the model lacks.
struct WheelLoads {
  Eigen::Vector4d wheel_N = Eigen::Vector4d::Zero();     ///< Drive r, drive l, caster r, l.
  Eigen::Vector2d anti_tip_N = Eigen::Vector2d::Zero();  ///< Anti-tip rollers right, left.
  /// World x, y of each ground wheel's centre, same order as wheel_N [m].
  Eigen::Matrix<double, 2, kGroundWheels> wheel_xy_m = Eigen::Matrix<double, 2, 4>::Zero();
};

/// Reads the loads of d's current contacts (after a step or mj_forward). Never allocates.
WheelLoads wheel_loads(const mjModel* m, const mjData* d, const model::ChairIds& ids) noexcept;

}  // namespace wheeltwin::sim
