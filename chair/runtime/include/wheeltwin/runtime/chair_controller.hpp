// One period of the chair's main controller: sensors -> plausibility checks -> safety
// supervisor -> reference (the host's trajectory in trajectory mode, the limited body-speed
// setpoint integrated in velocity mode) -> ControlLoop (the library) -> DC motor model -> PWM.
// configure() allocates; step() never allocates and never throws.
#pragma once

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/reference_buffer.hpp"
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
  /// when none was fresh), command the latest automatic command or nullptr, reference the
  /// host's trajectory (trajectory mode; command is then not used) or nullptr.
  ///
  /// Trajectory mode: the reference at t_s is the command the supervisor judges, as old as
  /// the host's last reference frame (no frame for safety.command_timeout_s trips the
  /// watchdog, as in velocity mode, unless the trajectory has ended); while it
  /// passes (at most rate-limited, a clip event) the law tracks the received pose, with the
  /// supervisor's setpoint as its speeds. The reference frame is mapped onto the odometry's
  /// by the trajectory's anchor when it starts. Under any stop (watchdog, out of range,
  /// obstacle, overrun, samples run dry: kFaultReferenceDry) the reference is the limited
  /// setpoint integrated, as in velocity mode; when the trajectory is followed again it is
  /// re-anchored so that its pose at that instant is where the chair stands.
  StepReport step(const SensorSample& sample, bool sample_ok, const MotionCommand* command,
                  double t_s, const ReferenceBuffer* reference = nullptr) noexcept;

  const SafetySupervisor& supervisor() const noexcept { return supervisor_; }
  const SensorMonitor& sensor_monitor() const noexcept { return monitor_; }
  const control::ControlLoop& loop() const noexcept { return loop_; }
  const control::Reference& reference() const noexcept { return ref_; }
  double period_s() const noexcept { return period_s_; }
  /// True when the last step's law tracked the host's trajectory.
  bool following() const noexcept { return following_; }

 private:
  // maps the reference frame onto the odometry's so that ref_pose is the current estimate
  void anchor(const Eigen::Vector3d& ref_pose) noexcept;
  Eigen::Vector3d to_odometry(const Eigen::Vector3d& ref_pose) const noexcept;
  // velocity mode: the setpoint sp integrated over h [s] into ref_
  void integrate_setpoint(const Eigen::Vector2d& sp, double h) noexcept;

  control::ControlLoop loop_;
  SafetySupervisor supervisor_;
  SensorMonitor monitor_;
  MotorParams motor_{};
  control::Reference ref_{};
  double period_s_ = 0.005;
  double last_t_s_ = 0.0;
  bool have_last_ = false;
  bool need_reset_ = true;
  MotionCommand trajectory_command_{};  // the reference's speeds, as the supervisor sees them
  std::uint32_t anchored_id_ = 0;       // trajectory whose anchor is in force (0: none)
  bool following_ = false;              // the last step tracked the trajectory
  Eigen::Vector3d anchor_ref_ = Eigen::Vector3d::Zero();  // anchor pose, reference frame
  Eigen::Vector3d anchor_odo_ = Eigen::Vector3d::Zero();  // the same pose, odometry frame
  double anchor_rot_rad_ = 0.0;                           // reference -> odometry rotation
};

}  // namespace wheeltwin::runtime
