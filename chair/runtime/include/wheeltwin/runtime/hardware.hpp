// The hardware abstraction of the chair's main controller: one sample of every sensor and
// local input in, PWM and drive power out. Backends: simulated_hardware.hpp (an internal
// plant, for smoke runs and tests) and link_hardware.hpp (a sub-controller over the link).
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/types.hpp"
#include "wheeltwin/runtime/motor_model.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::runtime {

/// Everything the main controller reads in one period.
struct SensorSample {
  control::Measurements meas{};  ///< Encoders, AHRS, ranges, with meas.t_s the sample time [s].
  SafetyInputs safety{};         ///< Ranges, temperatures, joystick, e-stop, mode, local reset.
};

/// Everything the main controller writes in one period.
struct Actuation {
  Eigen::Vector2d pwm = Eigen::Vector2d::Constant(kPwmStop);  ///< [right, left] [0, 100].
  bool drive_enable = false;  ///< Motor driver power; applied after the PWM.
};

/// A hardware backend. read() and write() run in the control period: they never allocate
/// and never throw.
class Hardware {
 public:
  virtual ~Hardware() = default;
  /// Fills *out with the newest sample at runtime time t_s [s]. False when no fresh sample
  /// is available (the caller then holds the PWM at stop).
  virtual bool read(double t_s, SensorSample* out) noexcept = 0;
  /// Applies the PWM, then the drive power.
  virtual void write(const Actuation& out) noexcept = 0;
  /// Backend name for reports ("sim", "link").
  virtual const char* name() const noexcept = 0;
};

}  // namespace wheeltwin::runtime
