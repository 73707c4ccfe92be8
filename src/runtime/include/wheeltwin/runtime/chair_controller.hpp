// One period of the chair's main controller: sensors -> plausibility checks -> safety
// supervisor -> limited
// body-speed reference -> ControlLoop (the library) -> DC motor model -> PWM. configure()
// allocates; step() never allocates and never throws.
#pragma once

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"
#include "wheeltwin/runtime/sensor_monitor.hpp"

namespace wheeltwin::runtime {

/// What one step decided, for telemetry and tests.
struct StepReport {
  SafetyOutput safety{};
  std::uint32_t sensor_checks = kSensorOk;  ///< SensorCheck bits this period's sample broke.
  control::Command command{};  ///< The library's torque and status (zero when not run).
  Actuation actuation{};       ///< What was written.
  bool sample_ok = false;      ///< The hardware gave a fresh sample.
};

/// The main controller's per-period logic, independent of clocks and sockets.
class ChairController {
 public:
  /// Configures the library's loop and the supervisor from config. Returns the library's
  /// status (kOk on success). Set-up only.
  control::Status configure(const RuntimeConfig& config);

  /// One period at runtime time t_s [s]: sample is the hardware's reading (sample_ok false
  /// when none was fresh), command the latest automatic command or nullptr. Fills *out with
  /// the actuation to write.
  StepReport step(const SensorSample& sample, bool sample_ok, const MotionCommand* command,
                  double t_s) noexcept;

  const SafetySupervisor& supervisor() const noexcept { return supervisor_; }
  const SensorMonitor& sensor_monitor() const noexcept { return monitor_; }
  const control::ControlLoop& loop() const noexcept { return loop_; }
  const control::Reference& reference() const noexcept { return ref_; }
  double period_s() const noexcept { return period_s_; }

 private:
  control::ControlLoop loop_;
  SafetySupervisor supervisor_;
  SensorMonitor monitor_;
  MotorParams motor_{};
  control::Reference ref_{};
  double period_s_ = 0.005;
  double last_t_s_ = 0.0;
  bool have_last_ = false;
  bool need_reset_ = true;
};

}  // namespace wheeltwin::runtime
