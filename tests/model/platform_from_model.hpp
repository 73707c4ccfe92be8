// The dissertation's platform quantities (the dissertation, ch. 3) computed from a compiled
// wheelchair model, so that models/README.md can state exactly what the model holds.
#pragma once

#include <mujoco/mujoco.h>

namespace wheeltwin::model_test {

/// Platform quantities of the chair at its reference configuration (qpos0: chassis level,
/// casters trailing). "Body" is everything except the two drive wheels (casters included).
/// Positions are in the chassis frame: origin P (axle midpoint), x forward, y left, z up.
struct PlatformFromModel {
  double m_kg = 0.0;           ///< Total mass m [kg].
  double m_w_kg = 0.0;         ///< Mass of one drive wheel m_w [kg] (mean of right and left).
  double m_c_kg = 0.0;         ///< Body mass m_c = m - 2 m_w [kg].
  double I_c_kgm2 = 0.0;       ///< Body yaw inertia about the vertical through C [kg m^2].
  double I_m_kgm2 = 0.0;       ///< Drive-wheel inertia about its vertical diameter [kg m^2].
  double I_w_kgm2 = 0.0;       ///< Drive-wheel spin inertia about its axle plus armature [kg m^2].
  double armature_kgm2 = 0.0;  ///< Reflected motor inertia (dof_armature) [kg m^2].
  double I_kgm2 = 0.0;         ///< I = I_c + 2 I_m + 2 m_w (d^2 + R^2) [kg m^2].
  double R_m = 0.0;            ///< Half track: half the distance between wheel centres [m].
  double r_m = 0.0;            ///< Drive-wheel radius (collision sphere) [m].
  double d_m = 0.0;            ///< x of the body centre of mass C [m].
  double C_y_m = 0.0;          ///< y of C [m] (zero for a symmetric chair).
  double C_z_m = 0.0;          ///< z of C above P [m].
};

/// Computes the quantities from the model at qpos0. Expects the body names chassis,
/// wheel_right, wheel_left, the joints wheel_right_joint / wheel_left_joint and the geom
/// wheel_right_collision; throws std::runtime_error naming a missing one.
PlatformFromModel platform_from_model(const mjModel* m);

}  // namespace wheeltwin::model_test
