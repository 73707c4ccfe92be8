#include "wheeltwin/control/wheel_speed_pi.hpp"

#include <cmath>

namespace wheeltwin::control {

void WheelSpeedPi::reset() noexcept {
  integral_.setZero();
  error_.setZero();
  ff_.setZero();
}

Eigen::Vector2d WheelSpeedPi::compute(const Eigen::Vector2d& w_ref_radps,
                                      const Eigen::Vector2d& w_radps, const Eigen::Vector2d& ff_Nm,
                                      double dt_s) noexcept {
  error_ = w_ref_radps - w_radps;
  ff_ = ff_Nm;
  integral_ += error_ * dt_s;
  return ff_ + kp_ * error_ + ki_ * integral_;
}

bool WheelSpeedPi::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  // back-calculation: the integrator holds exactly what the actuator could deliver
  bool clipped = false;
  for (int i = 0; i < 2; ++i) {
    const double wanted = ff_[i] + kp_ * error_[i] + ki_ * integral_[i];
    if (std::abs(wanted - applied_Nm[i]) <= 1e-12) continue;
    clipped = true;
    if (ki_ > 0.0) integral_[i] = (applied_Nm[i] - ff_[i] - kp_ * error_[i]) / ki_;
  }
  return clipped;
}

}  // namespace wheeltwin::control
