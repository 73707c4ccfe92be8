// Ground truth of the chassis from mjData: pose of the axle midpoint P and body speeds.
#pragma once

#include <mujoco/mujoco.h>

#include "wheeltwin/model/chair_model.hpp"

namespace wheeltwin::model {

/// Planar state of the chassis.
struct ChassisState {
  double x_m = 0, y_m = 0;  ///< Axle midpoint P in the world [m].
  double heading_rad = 0;   ///< Yaw of the chassis x axis [rad], in (-pi, pi].
  double roll_rad = 0, pitch_rad = 0;
  double v_mps = 0;        ///< Speed of P along the heading [m/s].
  double lateral_mps = 0;  ///< Speed of P across the heading (left positive) [m/s].
  double w_radps = 0;      ///< Yaw rate [rad/s].
};

/// Reads the chassis state from the free joint. Never allocates.
ChassisState chassis_state(const mjModel* m, const mjData* d, const ChairIds& ids) noexcept;

/// Roll, pitch, yaw (ZYX convention) of a unit quaternion (w, x, y, z) [rad].
void quat_to_rpy(const mjtNum q[4], double rpy[3]) noexcept;

/// Roll and pitch [rad] (ZYX convention, pitch positive nose down) of the frame a unit
/// quaternion (w, x, y, z) rotates into the world, measured against gravity (the world
/// vector gravity, any length > 0) rather than the world's z axis: what an attitude
/// reference reads on a road tilted by tilting gravity. Equal to quat_to_rpy's roll and pitch
/// when gravity points along -z.
void quat_to_gravity_roll_pitch(const mjtNum q[4], const mjtNum gravity[3], double rp[2]) noexcept;

}  // namespace wheeltwin::model
