#include "wheeltwin/runtime/chair_controller.hpp"

#include <cmath>

namespace wheeltwin::runtime {

control::Status ChairController::configure(const RuntimeConfig& config) {
  const control::Status s = loop_.configure(config.loop, config.law, config.gains);
  if (s != control::Status::kOk) return s;
  supervisor_ = SafetySupervisor(config.safety);
  monitor_ = SensorMonitor(config.sensors);
  motor_ = config.motor;
  period_s_ = 1.0 / config.loop.rate_hz;
  have_last_ = false;
  need_reset_ = true;
  ref_ = control::Reference{};
  return loop_.reset(Eigen::Vector3d::Zero(), 0.0);
}

StepReport ChairController::step(const SensorSample& sample, bool sample_ok,
                                 const MotionCommand* command, double t_s) noexcept {
  StepReport rep;
  const double dt = have_last_ ? t_s - last_t_s_ : period_s_;
  last_t_s_ = t_s;
  have_last_ = true;

  // plausibility of the finite readings, then the supervisor: it may cut everything below
  if (sample_ok) {
    rep.sensor_checks = monitor_.check(sample.meas);
  } else {
    monitor_.restart();
  }
  SafetyInputs in = sample.safety;
  in.t_s = t_s;
  in.sensor_faults = rep.sensor_checks;
  rep.safety = supervisor_.step(in, command, dt);
  rep.sample_ok = sample_ok;
  rep.actuation.drive_enable = rep.safety.drive_enable;
  if (!sample_ok || rep.safety.force_stop || !rep.safety.drive_enable) {
    need_reset_ = true;
    return rep;
  }

  // after any stop the law restarts from the current estimate, reference on the chair
  if (need_reset_) {
    // (a restart, not a reset: the AHRS yaw stays relative to the heading at boot)
    loop_.restart(sample.meas.t_s - period_s_);
    ref_ = control::Reference{};
    ref_.pose = loop_.state().pose_P;
    need_reset_ = false;
  }

  // reference: the limited setpoint, integrated for P_r; at rest it holds the chair where it is
  const Eigen::Vector2d& sp = rep.safety.setpoint;
  const double h = std::fmin(std::fmax(dt, 0.0), period_s_ * 10.0);
  ref_.eta_dot = h > 0.0 ? Eigen::Vector2d((sp - ref_.eta) / h) : Eigen::Vector2d::Zero();
  ref_.eta = sp;
  if (sp.isZero(0.0)) {
    ref_.pose = loop_.state().pose_P;
  } else {
    ref_.pose.x() += h * sp.x() * std::cos(ref_.pose.z());
    ref_.pose.y() += h * sp.x() * std::sin(ref_.pose.z());
    ref_.pose.z() += h * sp.y();
  }

  // library step, then torque to PWM through the motor model
  rep.command = loop_.step(sample.meas, nullptr, ref_);
  if (!control::is_usable(rep.command.status)) {
    need_reset_ = true;
    return rep;
  }
  for (int i = 0; i < 2; ++i) {
    rep.actuation.pwm[i] =
        pwm_for_torque(motor_, rep.command.torque_Nm[i], sample.meas.wheel_speed_radps[i]);
  }
  return rep;
}

}  // namespace wheeltwin::runtime
