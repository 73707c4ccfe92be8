// Simulated hardware: a small internal plant so that the runtime runs alone. Each wheel
// speed follows its PWM through the DC motor model driving half the chair's inertia;
// the body moves as a differential drive; motor temperatures follow the copper losses.
// The sub-controller's own PWM watchdog is modelled too: no write for loop_overrun_s sets
// the PWM to stop.
#pragma once

#include <cstdint>

#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/motor_thermal.hpp"

namespace wheeltwin::runtime {

/// Constant parameters of the simulated plant.
struct SimPlantParams {
  control::PlatformParams platform{};
  MotorParams motor{};
  double viscous_Nmsprad = 0.5;  ///< Rolling and gear loss per wheel speed [N m s/rad].
  MotorThermalParams thermal{};  ///< Motor temperatures from the copper losses.
  double pwm_watchdog_s = 0.05;  ///< Sub-controller PWM watchdog [s].
  double substep_s = 0.001;      ///< Plant integration step [s].
};

/// What the simulated sub-controller saw (for tests).
struct SimCounters {
  std::uint64_t writes = 0;
  std::uint64_t power_on_with_pwm_not_stop = 0;  ///< Drive enabled while PWM was not stop.
  std::uint64_t pwm_watchdog_trips = 0;
};

/// The simulated backend. Local inputs (joystick, e-stop, mode, reset, obstacles,
/// temperatures) are set by the owner through inputs().
class SimulatedHardware final : public Hardware {
 public:
  explicit SimulatedHardware(const SimPlantParams& params) noexcept;

  bool read(double t_s, SensorSample* out) noexcept override;
  void write(const Actuation& out) noexcept override;
  const char* name() const noexcept override { return "sim"; }

  /// Local inputs the next read() reports (t_s, and temperatures unless overridden, are
  /// filled in by the plant).
  SafetyInputs& inputs() noexcept { return inputs_; }
  /// When true, inputs().motor_temp_C is reported instead of the thermal model.
  void override_temperatures(bool on) noexcept { override_temps_ = on; }
  /// Advances the plant to t_s [s] under the applied PWM.
  void advance(double t_s) noexcept;

  const Actuation& applied() const noexcept { return applied_; }
  double time_s() const noexcept { return t_s_; }
  const Eigen::Vector3d& pose_P() const noexcept { return pose_; }
  const Eigen::Vector2d& wheel_speed_radps() const noexcept { return w_; }
  double body_speed_mps() const noexcept;
  const SimCounters& counters() const noexcept { return counters_; }

 private:
  SimPlantParams p_{};
  SafetyInputs inputs_{};
  bool override_temps_ = false;
  Actuation applied_{};
  double t_s_ = 0.0;
  double last_write_s_ = 0.0;
  Eigen::Vector2d w_ = Eigen::Vector2d::Zero();      // wheel speeds [rad/s]
  Eigen::Vector2d angle_ = Eigen::Vector2d::Zero();  // wheel angles [rad]
  MotorThermal thermal_;
  Eigen::Vector2d accel_ = Eigen::Vector2d::Zero();  // body [v_dot, w_dot]
  Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();   // P: x [m], y [m], th [rad]
  SimCounters counters_{};
};

}  // namespace wheeltwin::runtime
