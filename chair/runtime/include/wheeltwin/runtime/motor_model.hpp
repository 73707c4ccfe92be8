// The chair's drive through a DC motor model: the torque the controller wants becomes the
// PWM the sub-controller applies (50 = stop, below 50 forward, above 50 backward), and, for
// the simulated hardware, a PWM becomes a torque. All quantities are on the wheel side of
// the gearbox.
#pragma once

namespace wheeltwin::runtime {

/// Constant parameters of one drive motor and its driver, referred to the wheel.
struct MotorParams {
  double supply_V = 24.0;             ///< Battery voltage (two 12 V batteries) [V].
  double torque_constant_NmpA = 1.6;  ///< Wheel torque per armature current [N m/A].
  double back_emf_Vsprad = 1.6;       ///< Back-EMF per wheel speed [V s/rad].
  double resistance_ohm = 0.3;        ///< Armature resistance [ohm].
  double current_limit_A = 40.0;      ///< Driver current limit [A].
};

/// PWM value meaning "stop" (zero duty).
inline constexpr double kPwmStop = 50.0;

/// Duty in [-1, 1] (positive drives forward) from a PWM value in [0, 100].
constexpr double duty_from_pwm(double pwm) noexcept {
  return (kPwmStop - pwm) / kPwmStop;
}

/// PWM value in [0, 100] from a duty in [-1, 1].
constexpr double pwm_from_duty(double duty) noexcept {
  return kPwmStop - kPwmStop * duty;
}

/// PWM that makes the motor produce torque_Nm at wheel speed w_radps: the current is
/// limited to the driver's limit, the voltage to the supply. Finite for finite inputs;
/// a non-finite input gives kPwmStop.
double pwm_for_torque(const MotorParams& m, double torque_Nm, double w_radps) noexcept;

/// Torque the motor produces at wheel speed w_radps under a PWM value (current-limited).
double torque_for_pwm(const MotorParams& m, double pwm, double w_radps) noexcept;

/// Armature current [A] at pwm and w_radps (current-limited).
double current_for_pwm(const MotorParams& m, double pwm, double w_radps) noexcept;

}  // namespace wheeltwin::runtime
