#include "wheeltwin/runtime/motor_thermal.hpp"

namespace wheeltwin::runtime {

MotorThermal::MotorThermal(const MotorThermalParams& params) noexcept : p_(params) {
  reset();
}

void MotorThermal::reset() noexcept {
  temp_C_.setConstant(p_.ambient_C);
}

void MotorThermal::advance(double h_s, const Eigen::Vector2d& current_A, double resistance_ohm,
                           double gain_scale) noexcept {
  // copper losses heat each motor towards ambient + gain * loss
  for (int i = 0; i < 2; ++i) {
    const double loss_W = current_A[i] * current_A[i] * resistance_ohm;
    temp_C_[i] += h_s * (p_.ambient_C + p_.thermal_gain_CpW * gain_scale * loss_W - temp_C_[i]) /
                  p_.thermal_tau_s;
  }
}

}  // namespace wheeltwin::runtime
