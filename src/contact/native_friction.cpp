#include "wheeltwin/contact/native_friction.hpp"

#include "wheeltwin/control/wheel_kinematics.hpp"
#include "wheeltwin/model/chassis_state.hpp"

namespace wheeltwin::contact {

WheelContact NativeFriction::wheels(const mjModel* m, const mjData* d) const noexcept {
  WheelContact out;
  const model::ChassisState s = model::chassis_state(m, d, ids_);
  const Eigen::Vector2d rim_ground = control::rim_speeds_mps(platform_, {s.v_mps, s.w_radps});
  for (int i = 0; i < 2; ++i) {
    out.normal_load_N[i] = geom_normal_force(m, d, ids_.wheel_geom[i]);
    out.slip_mps[i] = platform_.r_m * d->qvel[ids_.wheel_dof[i]] - rim_ground[i];
  }
  return out;
}

}  // namespace wheeltwin::contact
