// The safety supervisor of the chair's runtime: it decides every period whether the drive
// may be powered, whether the PWM must be forced to stop, and which body-speed setpoint the
// controller may track. It enforces the obstacle stop, the latched motor over-temperature
// shutdown, the latched sensor fault (sensor_monitor.hpp), the e-stop, the manual/automatic modes,
// the start-up sequence, the joystick neutral interlock, the command watchdog, the loop-overrun
// stop and the motion limits. It never allocates and never throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace wheeltwin::runtime {

/// Configurable limits and thresholds of the supervisor.
struct SafetyLimits {
  double obstacle_stop_m = 0.5;             ///< Any range below this stops the chair [m].
  double over_temperature_C = 65.0;         ///< Motor temperature that latches a shutdown [deg C].
  double temperature_hysteresis_C = 5.0;    ///< Reset allowed only this far below the threshold.
  double accel_limit_mps2 = 1.0;            ///< Normal longitudinal acceleration limit [m/s^2].
  double emergency_decel_mps2 = 2.0;        ///< Deceleration of emergency stops [m/s^2].
  double speed_limit_mps = 1.0;             ///< Forward and backward speed limit [m/s].
  double yaw_rate_limit_radps = 1.0;        ///< Yaw-rate limit [rad/s].
  double yaw_accel_limit_radps2 = 2.0;      ///< Normal yaw acceleration limit [rad/s^2].
  double yaw_emergency_decel_radps2 = 4.0;  ///< Yaw deceleration of emergency stops [rad/s^2].
  double command_timeout_s = 0.1;           ///< An automatic command older than this is stale [s].
  double watchdog_stop_s = 0.5;             ///< A lost command stops the chair within this [s].
  double loop_overrun_s = 0.05;             ///< No step for this long zeroes the PWM [s].
  double joystick_neutral = 0.05;           ///< Deflection below this counts as neutral [-].
};

/// Checks the limits for consistency (all positive, the watchdog stop reachable with the
/// emergency decelerations). Returns nullptr when valid, otherwise the violated rule.
const char* validate(const SafetyLimits& limits) noexcept;

/// Operating mode; the chair starts in manual.
enum class Mode : std::uint8_t { kManual = 0, kAutomatic = 1 };

/// Bits of SafetyOutput::faults: why the supervisor restricts motion now.
enum SafetyFault : std::uint32_t {
  kFaultNone = 0,
  kFaultEstop = 1u << 0,               ///< E-stop pressed: PWM stop, drive off.
  kFaultOverTemperature = 1u << 1,     ///< Latched over-temperature shutdown.
  kFaultObstacle = 1u << 2,            ///< Obstacle within the stop distance.
  kFaultWatchdog = 1u << 3,            ///< Automatic command missing, stale or invalid.
  kFaultOverrun = 1u << 4,             ///< The loop did not run for loop_overrun_s.
  kFaultJoystickNotNeutral = 1u << 5,  ///< Waiting for the joystick to return to neutral.
  kFaultStartup = 1u << 6,             ///< Start-up: PWM reset to stop before drive power.
  kFaultSensor = 1u << 7,              ///< Latched implausible sensor reading: PWM stop, drive off.
  kFaultAccelClipped = 1u << 8,        ///< The speed setpoint lags the wanted speed: it changes at
                                       ///< accel_limit_mps2 (not while stopping for a fault).
  kFaultYawAccelClipped = 1u << 9,     ///< The yaw-rate setpoint lags the wanted yaw rate: it
                                       ///< changes at yaw_accel_limit_radps2.
  kFaultCommandRange = 1u << 10,       ///< The automatic command is beyond speed_limit_mps or
                                       ///< yaw_rate_limit_radps: rejected (the watchdog stops).
  kFaultReferenceDry = 1u << 11,       ///< Trajectory mode: the host's reference samples ran
                                       ///< out; stopping as for the watchdog (set by the
                                       ///< ChairController).
};

/// The name of one SafetyFault bit ("estop", "watchdog", ...), "unknown" for any other value.
const char* fault_name(std::uint32_t bit) noexcept;

/// What the chair's local inputs say this period. There is no network path into any field.
struct SafetyInputs {
  double t_s = 0.0;                                        ///< Runtime clock [s].
  Eigen::Vector4d range_m = Eigen::Vector4d::Constant(6);  ///< Ultrasound ranges [m].
  Eigen::Vector2d motor_temp_C = Eigen::Vector2d::Zero();  ///< Motor temperatures [deg C].
  Eigen::Vector2d joystick = Eigen::Vector2d::Zero();      ///< [x right, y forward] in [-1, 1].
  bool estop = false;                                      ///< E-stop button pressed.
  bool automatic = false;    ///< Local mode switch in the automatic position.
  bool local_reset = false;  ///< Local manual reset button (over-temperature, sensor latches).
  std::uint32_t sensor_faults = 0;  ///< SensorCheck bits of this period's sample (0: plausible).
};

/// The latest automatic command as received from the host.
struct MotionCommand {
  double received_t_s = 0.0;  ///< Runtime clock when it arrived [s].
  double v_mps = 0.0;         ///< Wanted forward speed [m/s].
  double w_radps = 0.0;       ///< Wanted yaw rate [rad/s].
  std::uint64_t id = 0;       ///< Increases with every received command (0: none yet).
};

/// The supervisor's decision for one period.
struct SafetyOutput {
  bool drive_enable = false;  ///< Motor driver power may be on.
  bool force_stop = false;    ///< PWM must be kPwmStop this period, whatever the controller says.
  Eigen::Vector2d setpoint = Eigen::Vector2d::Zero();  ///< Limited [v m/s, w rad/s] to track.
  std::uint32_t faults = kFaultNone;                   ///< SafetyFault bits.
  Mode mode = Mode::kManual;
};

/// Counters that the tests and the telemetry read.
struct SafetyCounters {
  std::uint64_t automatic_commands_applied = 0;  ///< Periods an automatic command drove the target.
  std::uint64_t watchdog_refreshes = 0;          ///< New valid commands that fed the watchdog.
  std::uint64_t over_temperature_trips = 0;
  std::uint64_t over_temperature_resets = 0;
  std::uint64_t overruns = 0;
  std::uint64_t sensor_fault_trips = 0;
  std::uint64_t sensor_fault_resets = 0;
};

/// Stateful supervisor; construct, then call step() once per period.
class SafetySupervisor {
 public:
  explicit SafetySupervisor(const SafetyLimits& limits = {}) noexcept : limits_(limits) {}

  /// One period: in are the local inputs, command the latest automatic command (nullptr when
  /// none was ever received), dt_s the time since the previous step [s].
  SafetyOutput step(const SafetyInputs& in, const MotionCommand* command, double dt_s) noexcept;

  bool over_temperature_latched() const noexcept { return over_temp_latched_; }
  /// SensorCheck bits seen since the sensor fault latched (0 when not latched).
  std::uint32_t sensor_fault_bits() const noexcept { return sensor_bits_; }
  Mode mode() const noexcept { return mode_; }
  const Eigen::Vector2d& setpoint() const noexcept { return setpoint_; }
  const SafetyCounters& counters() const noexcept { return counters_; }
  const SafetyLimits& limits() const noexcept { return limits_; }

 private:
  bool command_usable(const MotionCommand* command, double t_s, bool* out_of_range) noexcept;

  SafetyLimits limits_{};
  Mode mode_ = Mode::kManual;
  Eigen::Vector2d setpoint_ = Eigen::Vector2d::Zero();
  int startup_cycles_ = 0;    // periods of the start-up sequence done (0, 1, 2 = running)
  bool need_neutral_ = true;  // joystick must return to neutral before manual motion
  bool over_temp_latched_ = false;
  std::uint32_t sensor_bits_ = 0;  // latched SensorCheck bits; non-zero = sensor fault
  bool watchdog_tripped_ = false;
  std::uint64_t last_command_id_ = 0;
  SafetyCounters counters_{};
};

}  // namespace wheeltwin::runtime
