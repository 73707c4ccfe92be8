#include "wheeltwin/runtime/simulated_hardware.hpp"

#include <cmath>

namespace wheeltwin::runtime {

SimulatedHardware::SimulatedHardware(const SimPlantParams& params) noexcept
    : p_(params), thermal_(params.thermal) {
  inputs_.motor_temp_C = thermal_.temperature_C();
}

double SimulatedHardware::body_speed_mps() const noexcept {
  return 0.5 * p_.platform.r_m * (w_.x() + w_.y());
}

void SimulatedHardware::advance(double t_s) noexcept {
  const control::PlatformParams& pp = p_.platform;
  // each wheel drives half the translational inertia plus its own spin inertia
  const double J = pp.I_w_kgm2 + 0.5 * pp.m_kg * pp.r_m * pp.r_m;
  while (t_s_ < t_s) {
    const double h = std::fmin(p_.substep_s, t_s - t_s_);
    // sub-controller PWM watchdog: a silent main controller means stop
    if (t_s_ - last_write_s_ > p_.pwm_watchdog_s &&
        applied_.pwm != Eigen::Vector2d::Constant(kPwmStop)) {
      applied_.pwm.setConstant(kPwmStop);
      ++counters_.pwm_watchdog_trips;
    }
    Eigen::Vector2d w_dot = Eigen::Vector2d::Zero();
    Eigen::Vector2d i_A = Eigen::Vector2d::Zero();
    for (int i = 0; i < 2; ++i) {
      const double pwm = applied_.drive_enable ? applied_.pwm[i] : kPwmStop;
      i_A[i] = applied_.drive_enable ? current_for_pwm(p_.motor, pwm, w_[i]) : 0.0;
      const double tau = p_.motor.torque_constant_NmpA * i_A[i] - p_.viscous_Nmsprad * w_[i];
      w_dot[i] = tau / J;
    }
    // copper losses heat the motors
    thermal_.advance(h, i_A, p_.motor.resistance_ohm);
    w_ += h * w_dot;
    angle_ += h * w_;
    const double v = 0.5 * pp.r_m * (w_.x() + w_.y());
    const double w = pp.r_m * (w_.x() - w_.y()) / (2.0 * pp.R_m);
    accel_ << 0.5 * pp.r_m * (w_dot.x() + w_dot.y()),
        pp.r_m * (w_dot.x() - w_dot.y()) / (2.0 * pp.R_m);
    pose_.x() += h * v * std::cos(pose_.z());
    pose_.y() += h * v * std::sin(pose_.z());
    pose_.z() += h * w;
    t_s_ += h;
  }
}

bool SimulatedHardware::read(double t_s, SensorSample* out) noexcept {
  advance(t_s);
  control::Measurements& m = out->meas;
  m.t_s = t_s;
  m.wheel_angle_rad = angle_;
  m.wheel_speed_radps = w_;
  const double w = p_.platform.r_m * (w_.x() - w_.y()) / (2.0 * p_.platform.R_m);
  const double v = body_speed_mps();
  m.accel_body_mps2 << accel_.x(), v * w, p_.platform.g_mps2;
  m.gyro_body_radps << 0.0, 0.0, w;
  m.rpy_rad << 0.0, 0.0, pose_.z();
  m.range_m = inputs_.range_m.cwiseMax(0.2).cwiseMin(6.0);
  out->safety = inputs_;
  out->safety.t_s = t_s;
  if (!override_temps_) out->safety.motor_temp_C = thermal_.temperature_C();
  return true;
}

void SimulatedHardware::write(const Actuation& out) noexcept {
  // PWM first, then drive power, as the sub-controller does
  ++counters_.writes;
  applied_.pwm = out.pwm;
  if (out.drive_enable && !applied_.drive_enable &&
      out.pwm != Eigen::Vector2d::Constant(kPwmStop)) {
    ++counters_.power_on_with_pwm_not_stop;
  }
  applied_.drive_enable = out.drive_enable;
  last_write_s_ = t_s_;
}

}  // namespace wheeltwin::runtime
