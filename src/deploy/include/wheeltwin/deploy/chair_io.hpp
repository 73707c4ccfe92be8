// The twin as the chair's I/O: what the sub-controller's sensors and local inputs would read
// from the simulated chair, and the drive that turns the main controller's PWM into wheel
// torque through the runtime's DC motor model (24 V, back-EMF from the simulated wheel
// speed, current limit), with the motors heating through the runtime's thermal model.
#pragma once

#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/motor_model.hpp"
#include "wheeltwin/runtime/motor_thermal.hpp"
#include "wheeltwin/sim/simulation.hpp"

namespace wheeltwin::deploy {

/// The motors' electromagnetic parking brakes (fail-safe: engaged whenever drive power is
/// off, as ISO 7176-14 power chairs have them): a stiff spring-damper on the wheel angle from
/// where the brake engaged, slipping at the holding torque.
struct BrakeParams {
  double holding_torque_Nm = 40.0;       ///< Slip torque per wheel [N m] (17 N m holds 6 deg).
  double stiffness_Nm_per_rad = 2000.0;  ///< Spring on the wheel angle [N m/rad].
  double damping_Nms_per_rad = 100.0;    ///< Damper on the wheel speed [N m s/rad].
};

/// Constant parameters of the chair's drive as the twin models it.
struct ChairIoParams {
  runtime::MotorParams motor{};           ///< The runtime configuration's motor model.
  runtime::MotorThermalParams thermal{};  ///< Motor temperatures from copper losses.
  BrakeParams brake{};                    ///< Parking brakes, engaged with drive power off.
};

/// Sensors out, actuation in, on one Simulation. Never allocates, never throws.
class ChairIo {
 public:
  ChairIo(const sim::Simulation& sim, const ChairIoParams& params) noexcept;

  /// Motors back at ambient, PWM at stop, drive power off.
  void reset() noexcept;
  /// The sample the chair's sensors give at t_s [s]: encoders, AHRS, the four rangefinders,
  /// motor temperatures, joystick at neutral, mode switch automatic, e-stop released.
  void read(double t_s, runtime::SensorSample* out) const noexcept;
  /// Holds an actuation until the next one (zero-order hold of PWM and drive power). A
  /// non-finite PWM is taken as stop.
  void apply(const runtime::Actuation& actuation) noexcept;
  /// Factor on the motors' temperature rise per copper-loss watt (1: nominal).
  void set_thermal_gain_scale(double scale) noexcept { gain_scale_ = scale; }

  /// Wheel torque [right, left] [N m] for the physics step starting now: the motor model's
  /// current at the held PWM and the wheels' current speed; with drive power off the parking
  /// brakes' torque instead.
  Eigen::Vector2d begin_step() noexcept;
  /// After a physics step of dt_s [s]: the motors heat with the step's currents.
  void end_step(double dt_s) noexcept;

  const runtime::Actuation& applied() const noexcept { return applied_; }
  const runtime::MotorThermal& thermal() const noexcept { return thermal_; }
  const Eigen::Vector2d& current_A() const noexcept { return current_A_; }

 private:
  const sim::Simulation& sim_;
  ChairIoParams p_{};
  runtime::MotorThermal thermal_;
  runtime::Actuation applied_{};
  Eigen::Vector2d current_A_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d brake_angle_rad_ = Eigen::Vector2d::Zero();  // where each brake holds
  bool braking_ = false;
  double gain_scale_ = 1.0;
};

}  // namespace wheeltwin::deploy
