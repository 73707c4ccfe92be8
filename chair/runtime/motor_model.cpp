#include "wheeltwin/runtime/motor_model.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::runtime {

double pwm_for_torque(const MotorParams& m, double torque_Nm, double w_radps) noexcept {
  if (!std::isfinite(torque_Nm) || !std::isfinite(w_radps)) return kPwmStop;
  // current for the torque, within the driver limit; voltage = i R + back-EMF
  const double i_A =
      std::clamp(torque_Nm / m.torque_constant_NmpA, -m.current_limit_A, m.current_limit_A);
  const double u_V = i_A * m.resistance_ohm + m.back_emf_Vsprad * w_radps;
  const double duty = std::clamp(u_V / m.supply_V, -1.0, 1.0);
  return pwm_from_duty(duty);
}

double current_for_pwm(const MotorParams& m, double pwm, double w_radps) noexcept {
  const double u_V = std::clamp(duty_from_pwm(pwm), -1.0, 1.0) * m.supply_V;
  const double i_A = (u_V - m.back_emf_Vsprad * w_radps) / m.resistance_ohm;
  return std::clamp(i_A, -m.current_limit_A, m.current_limit_A);
}

double torque_for_pwm(const MotorParams& m, double pwm, double w_radps) noexcept {
  return m.torque_constant_NmpA * current_for_pwm(m, pwm, w_radps);
}

}  // namespace wheeltwin::runtime
