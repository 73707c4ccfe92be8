#include "wheeltwin/model/chassis_state.hpp"

#include <cmath>

namespace wheeltwin::model {

void quat_to_rpy(const mjtNum q[4], double rpy[3]) noexcept {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  rpy[0] = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double s = 2.0 * (w * y - z * x);
  rpy[1] = std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s));
  rpy[2] = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

void quat_to_gravity_roll_pitch(const mjtNum q[4], const mjtNum gravity[3], double rp[2]) noexcept {
  // "up" (against gravity) in the frame's axes, u = R' (-g / |g|), and for R = Rz Ry Rx
  // u = (-sin(pitch), cos(pitch) sin(roll), cos(pitch) cos(roll))
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double n =
      std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
  const double g[3] = {-gravity[0] / n, -gravity[1] / n, -gravity[2] / n};
  // rows of R' are the columns of R
  const double u[3] = {(1.0 - 2.0 * (y * y + z * z)) * g[0] + 2.0 * (x * y + w * z) * g[1] +
                           2.0 * (x * z - w * y) * g[2],
                       2.0 * (x * y - w * z) * g[0] + (1.0 - 2.0 * (x * x + z * z)) * g[1] +
                           2.0 * (y * z + w * x) * g[2],
                       2.0 * (x * z + w * y) * g[0] + 2.0 * (y * z - w * x) * g[1] +
                           (1.0 - 2.0 * (x * x + y * y)) * g[2]};
  rp[0] = std::atan2(u[1], u[2]);
  rp[1] = std::atan2(-u[0], std::hypot(u[1], u[2]));
}

ChassisState chassis_state(const mjModel* m, const mjData* d, const ChairIds& ids) noexcept {
  (void)m;
  ChassisState s;
  const mjtNum* q = d->qpos + ids.root_qpos;
  const mjtNum* qd = d->qvel + ids.root_qvel;
  s.x_m = q[0];
  s.y_m = q[1];
  double rpy[3];
  quat_to_rpy(q + 3, rpy);
  s.roll_rad = rpy[0];
  s.pitch_rad = rpy[1];
  s.heading_rad = rpy[2];
  // free joint: linear velocity in world, angular velocity in the body frame
  const double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
  s.v_mps = c * qd[0] + sn * qd[1];
  s.lateral_mps = -sn * qd[0] + c * qd[1];
  mjtNum w_world[3];
  mju_rotVecQuat(w_world, qd + 3, q + 3);
  s.w_radps = w_world[2];
  return s;
}

}  // namespace wheeltwin::model
