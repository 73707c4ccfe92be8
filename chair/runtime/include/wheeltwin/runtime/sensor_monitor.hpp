// Plausibility checks of the chair's finite sensor readings. Non-finite readings are the
// library's job (they stop the chair while they last); this monitor catches readings that
// are finite but physically impossible: encoder speeds beyond the motor's reach, wheel
// accelerations beyond what the torque limit can produce, encoder angles that disagree with
// the encoder speeds, attitudes and body rates out of range, an AHRS yaw that disagrees
// with the gyro. The safety supervisor latches any of them as a sensor fault. It never
// allocates and never throws.
#pragma once

#include <cstdint>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::runtime {

/// Physical bounds of plausible readings; the defaults fit the chair of
/// chair/config/chair.yaml.
struct SensorLimits {
  double max_wheel_speed_radps = 18.0;  ///< Above the motors' 15 rad/s no-load speed [rad/s].
  /// Encoder speed step the drive alone can give: 1.5 x torque limit / wheel inertia
  /// [rad/s^2]. A larger step is plausible only with an impact (impact_mps2).
  double max_wheel_accel_radps2 = 600.0;
  /// Change of an accelerometer axis between consecutive samples that marks an impact on the
  /// chair [m/s^2]. Beyond its drive's reach a wheel changes speed only under an outside force
  /// (a kerb's face, a wheel landing or regaining grip), which the body feels: a wheel-speed
  /// step beyond max_wheel_accel_radps2 passes when the accelerometer shows an impact in the
  /// step's sample, the one before or the one after (so it is judged one sample late). The
  /// drive itself changes the specific force by at most 2 x torque rate limit x period /
  /// (r m) = 1.2 m/s^2 per 5 ms on the chair of chair/config/chair.yaml.
  double impact_mps2 = 3.0;
  double angle_tolerance_rad = 0.01;  ///< Encoder angle vs integrated speed, per sample and
                                      ///< per window [rad].
  double max_tilt_rad = 0.5;          ///< |roll| and |pitch| bound [rad].
  double max_body_rate_radps = 6.0;   ///< Each gyro axis [rad/s].
  /// Each accelerometer axis [m/s^2]: the sensor's full scale (the UM6's +-4 g,
  /// models/README.md). A kerb strike or a 50 mm drop drives a real accelerometer to its full
  /// scale (0.99 m/s landing speed stopped within a tyre's few millimetres is 5-10 g), so
  /// only a reading beyond what the sensor can report is implausible.
  double max_specific_force_mps2 = 39.24;
  double window_s = 0.1;  ///< AHRS yaw vs gyro, encoder angles vs speeds: compared over this [s].
  double yaw_tolerance_rad = 0.05;    ///< Allowed yaw difference over one window [rad].
  double max_sample_gap_s = 0.02;     ///< Longer gaps restart the comparisons [s]; a
                                      ///< frozen reading is compared regardless.
  double timestamp_jitter_s = 0.005;  ///< A sample may be this much older than its stamp [s].
};

/// Checks the limits (all positive and finite). Returns nullptr when valid, else the rule.
const char* validate(const SensorLimits& limits) noexcept;

/// Bits of SensorMonitor::check(): which plausibility rule a reading broke.
enum SensorCheck : std::uint32_t {
  kSensorOk = 0,
  kSensorWheelSpeed = 1u << 0,   ///< An encoder speed beyond max_wheel_speed_radps.
  kSensorWheelAccel = 1u << 1,   ///< An encoder speed step beyond max_wheel_accel_radps2
                                 ///< with no impact (impact_mps2); reported a sample late.
  kSensorWheelAngle = 1u << 2,   ///< Encoder angle steps not explained by the speeds.
  kSensorTilt = 1u << 3,         ///< Roll or pitch beyond max_tilt_rad.
  kSensorBodyRate = 1u << 4,     ///< A gyro axis beyond max_body_rate_radps.
  kSensorAccel = 1u << 5,        ///< An accelerometer axis beyond max_specific_force_mps2.
  kSensorYawVsGyro = 1u << 6,    ///< AHRS yaw change not explained by the gyro.
  kSensorTimeReversed = 1u << 7  ///< The sample time went backwards.
};

/// Stateful monitor; call check() once per finite sample.
class SensorMonitor {
 public:
  explicit SensorMonitor(const SensorLimits& limits = {}) noexcept : limits_(limits) {}

  /// Checks one sample against the limits and against the previous sample. Returns the
  /// SensorCheck bits it broke (kSensorOk when plausible). Non-finite samples return
  /// kSensorOk and restart the comparisons: they are reported elsewhere.
  std::uint32_t check(const control::Measurements& meas) noexcept;

  /// Forgets the previous sample (the next check() compares against nothing).
  void restart() noexcept {
    have_prev_ = false;
    step_pending_ = false;
    impact_prev_ = false;
  }

  const SensorLimits& limits() const noexcept { return limits_; }

 private:
  SensorLimits limits_{};
  bool have_prev_ = false;
  control::Measurements prev_{};
  // a wheel-speed step beyond the drive's reach waiting for the next sample's impact, and
  // whether the last comparison showed one
  bool step_pending_ = false;
  bool impact_prev_ = false;
  void open_window(const control::Measurements& m) noexcept;

  // comparison window: readings when it opened, integrals of the rates since
  double window_t0_s_ = 0.0;
  double window_yaw0_rad_ = 0.0;
  double window_gyro_rad_ = 0.0;
  Eigen::Vector2d window_angle0_rad_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d window_speed_int_rad_ = Eigen::Vector2d::Zero();
  double window_speed_max_radps_ = 0.0;
};

}  // namespace wheeltwin::runtime
