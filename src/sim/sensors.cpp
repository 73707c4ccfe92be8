#include "wheeltwin/sim/sensors.hpp"

#include <algorithm>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/model/chassis_state.hpp"

namespace wheeltwin::sim {

control::Measurements read_measurements(const mjModel* m, const mjData* d,
                                        const model::ChairIds& ids, double t_s,
                                        double start_yaw_rad) noexcept {
  control::Measurements out;
  const mjtNum* s = d->sensordata;
  out.t_s = t_s;
  for (int i = 0; i < 2; ++i) {
    out.wheel_angle_rad[i] = s[ids.enc_pos[i]];
    out.wheel_speed_radps[i] = s[ids.enc_vel[i]];
  }
  for (int k = 0; k < 3; ++k) {
    out.accel_body_mps2[k] = s[ids.imu_accel + k];
    out.gyro_body_radps[k] = s[ids.imu_gyro + k];
  }
  double rpy[3];
  model::quat_to_rpy(s + ids.imu_quat, rpy);
  // roll and pitch against gravity, which a uniform slope tilts
  model::quat_to_gravity_roll_pitch(s + ids.imu_quat, m->opt.gravity, rpy);
  out.rpy_rad = {rpy[0], rpy[1], control::wrap_angle(rpy[2] - start_yaw_rad)};
  for (int i = 0; i < 4; ++i) {
    const double r = s[ids.range[i]];
    out.range_m[i] = r < 0.0 ? kRangeMax_m : std::clamp(r, kRangeMin_m, kRangeMax_m);
  }
  return out;
}

}  // namespace wheeltwin::sim
