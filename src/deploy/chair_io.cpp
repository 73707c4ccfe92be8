#include "wheeltwin/deploy/chair_io.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::deploy {

ChairIo::ChairIo(const sim::Simulation& sim, const ChairIoParams& params) noexcept
    : sim_(sim), p_(params), thermal_(params.thermal) {}

void ChairIo::reset() noexcept {
  thermal_.reset();
  applied_ = runtime::Actuation{};
  current_A_.setZero();
  braking_ = false;
  gain_scale_ = 1.0;
}

void ChairIo::read(double t_s, runtime::SensorSample* out) const noexcept {
  out->meas = sim_.measurements(t_s);
  runtime::SafetyInputs& in = out->safety;
  in.t_s = t_s;
  in.range_m = out->meas.range_m;
  for (int i = 0; i < 2; ++i) {
    in.motor_temp_C[i] = sim_.sensors().motor_temperature_C(i, thermal_.temperature_C()[i], t_s);
  }
  in.joystick.setZero();
  in.estop = false;
  in.automatic = true;
  in.local_reset = false;
}

void ChairIo::apply(const runtime::Actuation& actuation) noexcept {
  applied_.drive_enable = actuation.drive_enable;
  for (int i = 0; i < 2; ++i) {
    applied_.pwm[i] = std::isfinite(actuation.pwm[i]) ? actuation.pwm[i] : runtime::kPwmStop;
  }
}

Eigen::Vector2d ChairIo::begin_step() noexcept {
  const mjData* d = sim_.data();
  const model::ChairIds& ids = sim_.chair().ids;
  if (applied_.drive_enable) {
    braking_ = false;
    for (int i = 0; i < 2; ++i) {
      current_A_[i] =
          runtime::current_for_pwm(p_.motor, applied_.pwm[i], d->qvel[ids.wheel_dof[i]]);
    }
    return p_.motor.torque_constant_NmpA * current_A_;
  }

  // drive power off: the brakes hold from where they engaged, slipping at the holding torque
  current_A_.setZero();
  Eigen::Vector2d tau;
  const BrakeParams& b = p_.brake;
  for (int i = 0; i < 2; ++i) {
    const double angle = d->qpos[ids.wheel_qpos[i]];
    if (!braking_) brake_angle_rad_[i] = angle;
    const double spring_limit = b.holding_torque_Nm / b.stiffness_Nm_per_rad;
    brake_angle_rad_[i] =
        std::clamp(brake_angle_rad_[i], angle - spring_limit, angle + spring_limit);
    const double t = -b.stiffness_Nm_per_rad * (angle - brake_angle_rad_[i]) -
                     b.damping_Nms_per_rad * d->qvel[ids.wheel_dof[i]];
    tau[i] = std::clamp(t, -b.holding_torque_Nm, b.holding_torque_Nm);
  }
  braking_ = true;
  return tau;
}

void ChairIo::end_step(double dt_s) noexcept {
  thermal_.advance(dt_s, current_A_, p_.motor.resistance_ohm, gain_scale_);
}

}  // namespace wheeltwin::deploy
