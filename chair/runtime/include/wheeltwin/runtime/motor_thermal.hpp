// The drive motors' temperatures from their copper losses: each motor is a first-order
// thermal mass heating towards ambient + gain * i^2 R with a time constant. One model, used by
// the runtime's simulated hardware and by the twin when it plays the chair's I/O.
#pragma once

#include <Eigen/Core>

namespace wheeltwin::runtime {

/// Constant parameters of the motors' thermal model.
struct MotorThermalParams {
  double ambient_C = 25.0;         ///< Ambient and initial motor temperature [deg C].
  double thermal_gain_CpW = 0.05;  ///< Steady temperature rise per copper-loss watt [deg C/W].
  double thermal_tau_s = 300.0;    ///< Thermal time constant [s].
};

/// Temperatures of the two drive motors [right, left]. Never allocates, never throws.
class MotorThermal {
 public:
  explicit MotorThermal(const MotorThermalParams& params = {}) noexcept;

  /// Back to ambient temperature.
  void reset() noexcept;
  /// Advances by h_s [s] (explicit Euler) with the armature currents current_A [A] through
  /// resistance_ohm [ohm]; gain_scale multiplies the temperature rise per watt (a blocked
  /// fan raises it; 1 is the nominal motor).
  void advance(double h_s, const Eigen::Vector2d& current_A, double resistance_ohm,
               double gain_scale = 1.0) noexcept;

  const Eigen::Vector2d& temperature_C() const noexcept { return temp_C_; }
  const MotorThermalParams& params() const noexcept { return p_; }

 private:
  MotorThermalParams p_{};
  Eigen::Vector2d temp_C_ = Eigen::Vector2d::Zero();
};

}  // namespace wheeltwin::runtime
