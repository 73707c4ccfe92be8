#include "wheeltwin/deploy/logged_actuation_driver.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::deploy {

LoggedActuationDriver::LoggedActuationDriver(const sim::Simulation& sim, const ChairIoParams& io,
                                             const LoggedActuation& actuation) noexcept
    : io_(sim, io), log_(actuation) {}

void LoggedActuationDriver::start(const control::Oracle& /*truth*/) noexcept {
  io_.reset();
  k_ = 0;
  torque_.setZero();
}

control::Status LoggedActuationDriver::control(double /*t_s*/, const control::Oracle& /*truth*/,
                                               const control::Reference& /*ref*/,
                                               const char** /*abort_cause*/) noexcept {
  const std::size_t n = log_.periods();
  if (n == 0) return control::Status::kOk;
  const std::size_t k = std::min(k_++, n - 1);
  if (log_.pwm) {
    runtime::Actuation a;
    a.pwm = {log_.pwm_r[k], log_.pwm_l[k]};
    a.drive_enable = log_.drive_enable[k];
    io_.apply(a);
  } else {
    // a non-finite logged torque is taken as none
    const double r = log_.torque_r_Nm[k], l = log_.torque_l_Nm[k];
    torque_ = {std::isfinite(r) ? r : 0.0, std::isfinite(l) ? l : 0.0};
  }
  return control::Status::kOk;
}

Eigen::Vector2d LoggedActuationDriver::begin_step() noexcept {
  return log_.pwm ? io_.begin_step() : torque_;
}

void LoggedActuationDriver::end_step(double dt_s) noexcept {
  if (log_.pwm) io_.end_step(dt_s);
}

}  // namespace wheeltwin::deploy
