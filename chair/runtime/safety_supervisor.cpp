#include "wheeltwin/runtime/safety_supervisor.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::runtime {
namespace {

// moves x towards target by at most step, landing exactly on it; *limited when it could not
double approach(double x, double target, double step, bool* limited) noexcept {
  *limited = false;
  if (std::abs(target - x) <= step * (1.0 + 1e-9)) return target;
  *limited = true;
  return x + std::clamp(target - x, -step, step);
}

}  // namespace

const char* fault_name(std::uint32_t bit) noexcept {
  switch (bit) {
    case kFaultEstop:
      return "estop";
    case kFaultOverTemperature:
      return "over_temperature";
    case kFaultObstacle:
      return "obstacle_stop";
    case kFaultWatchdog:
      return "watchdog_stop";
    case kFaultOverrun:
      return "overrun";
    case kFaultJoystickNotNeutral:
      return "joystick_not_neutral";
    case kFaultStartup:
      return "startup";
    case kFaultSensor:
      return "sensor_fault";
    case kFaultAccelClipped:
      return "accel_clipped";
    case kFaultYawAccelClipped:
      return "yaw_accel_clipped";
    case kFaultCommandRange:
      return "command_out_of_range";
    case kFaultReferenceDry:
      return "reference_dry";
    default:
      return "unknown";
  }
}

const char* validate(const SafetyLimits& l) noexcept {
  if (!control::positive_finite(l.obstacle_stop_m)) return "obstacle_stop_m must be > 0";
  if (!(l.over_temperature_C >= 60.0 && l.over_temperature_C <= 70.0)) {
    return "over_temperature_C must be in [60, 70]";
  }
  if (!(l.temperature_hysteresis_C >= 0.0 && l.temperature_hysteresis_C < 30.0)) {
    return "temperature_hysteresis_C must be in [0, 30)";
  }
  if (!control::positive_finite(l.accel_limit_mps2) ||
      !control::positive_finite(l.emergency_decel_mps2) ||
      !control::positive_finite(l.yaw_accel_limit_radps2) ||
      !control::positive_finite(l.yaw_emergency_decel_radps2)) {
    return "accelerations must be > 0";
  }
  if (l.emergency_decel_mps2 < l.accel_limit_mps2) {
    return "emergency_decel_mps2 must be >= accel_limit_mps2";
  }
  if (!control::positive_finite(l.speed_limit_mps) ||
      !control::positive_finite(l.yaw_rate_limit_radps)) {
    return "speed limits must be > 0";
  }
  if (!control::positive_finite(l.command_timeout_s) ||
      !control::positive_finite(l.watchdog_stop_s) || !control::positive_finite(l.loop_overrun_s)) {
    return "times must be > 0";
  }
  if (l.command_timeout_s >= l.watchdog_stop_s) {
    return "command_timeout_s must be < watchdog_stop_s";
  }
  if (l.speed_limit_mps > l.emergency_decel_mps2 * l.watchdog_stop_s + 1e-12 ||
      l.yaw_rate_limit_radps > l.yaw_emergency_decel_radps2 * l.watchdog_stop_s + 1e-12) {
    return "speed limits must be stoppable within watchdog_stop_s at the emergency decelerations";
  }
  if (!(l.joystick_neutral > 0.0 && l.joystick_neutral < 0.5)) {
    return "joystick_neutral must be in (0, 0.5)";
  }
  return nullptr;
}

bool SafetySupervisor::command_usable(const MotionCommand* c, double t_s,
                                      bool* out_of_range) noexcept {
  *out_of_range = false;
  if (c == nullptr || c->id == 0) {
    watchdog_tripped_ = true;
    return false;
  }
  const double age_s = t_s - c->received_t_s;
  const bool finite = std::isfinite(c->v_mps) && std::isfinite(c->w_radps);
  *out_of_range = finite && (std::abs(c->v_mps) > limits_.speed_limit_mps ||
                             std::abs(c->w_radps) > limits_.yaw_rate_limit_radps);
  const bool valid = finite && !*out_of_range;
  const bool fresh = std::isfinite(age_s) && age_s >= 0.0 && age_s <= limits_.command_timeout_s;
  // a new valid command feeds the watchdog, and re-arms it after a trip
  if (valid && fresh && c->id != last_command_id_) {
    last_command_id_ = c->id;
    ++counters_.watchdog_refreshes;
    watchdog_tripped_ = false;
  }
  if (!valid || !fresh) watchdog_tripped_ = true;
  return !watchdog_tripped_;
}

SafetyOutput SafetySupervisor::step(const SafetyInputs& in, const MotionCommand* command,
                                    double dt_s) noexcept {
  SafetyOutput out;
  const SafetyLimits& l = limits_;
  const double dt = std::isfinite(dt_s) && dt_s > 0.0 ? dt_s : 0.0;

  // over-temperature: latch on any hot or unreadable motor; only the local reset clears it
  const bool hot =
      !in.motor_temp_C.allFinite() || in.motor_temp_C.maxCoeff() >= l.over_temperature_C;
  if (hot && !over_temp_latched_) {
    over_temp_latched_ = true;
    ++counters_.over_temperature_trips;
  }
  const bool cooled =
      in.motor_temp_C.allFinite() &&
      in.motor_temp_C.maxCoeff() < l.over_temperature_C - l.temperature_hysteresis_C;
  if (over_temp_latched_ && in.local_reset && cooled) {
    over_temp_latched_ = false;
    ++counters_.over_temperature_resets;
  }

  // implausible sensor reading: latch; only the local reset with plausible readings clears it
  if (in.sensor_faults != 0) {
    if (sensor_bits_ == 0) ++counters_.sensor_fault_trips;
    sensor_bits_ |= in.sensor_faults;
  } else if (sensor_bits_ != 0 && in.local_reset) {
    sensor_bits_ = 0;
    ++counters_.sensor_fault_resets;
  }

  // mode: the local switch; entering manual needs the joystick at neutral again
  const Mode wanted = in.automatic ? Mode::kAutomatic : Mode::kManual;
  if (wanted != mode_) {
    mode_ = wanted;
    if (mode_ == Mode::kManual) need_neutral_ = true;
  }
  out.mode = mode_;

  // power cut: e-stop, latched over-temperature or sensor fault; start-up begins again after
  if (in.estop || over_temp_latched_ || sensor_bits_ != 0) {
    out.faults |= in.estop ? kFaultEstop : kFaultNone;
    out.faults |= over_temp_latched_ ? kFaultOverTemperature : kFaultNone;
    out.faults |= sensor_bits_ != 0 ? kFaultSensor : kFaultNone;
    out.force_stop = true;
    out.drive_enable = false;
    setpoint_.setZero();
    startup_cycles_ = 0;
    need_neutral_ = true;
    watchdog_tripped_ = true;
    out.setpoint = setpoint_;
    return out;
  }

  // start-up: one period PWM stop with power off, one with power on, then running
  if (startup_cycles_ < 2) {
    out.faults |= kFaultStartup;
    out.force_stop = true;
    out.drive_enable = startup_cycles_ == 1;
    ++startup_cycles_;
    setpoint_.setZero();
    out.setpoint = setpoint_;
    return out;
  }
  out.drive_enable = true;

  // target from the mode's source
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  bool emergency = false;
  const bool joystick_ok = in.joystick.allFinite() && in.joystick.cwiseAbs().maxCoeff() <= 1.0;
  if (joystick_ok && in.joystick.cwiseAbs().maxCoeff() <= l.joystick_neutral) need_neutral_ = false;
  if (mode_ == Mode::kManual) {
    if (need_neutral_ || !joystick_ok) {
      out.faults |= kFaultJoystickNotNeutral;
      emergency = !joystick_ok;
    } else {
      target << in.joystick.y() * l.speed_limit_mps, -in.joystick.x() * l.yaw_rate_limit_radps;
    }
  } else {
    bool out_of_range = false;
    if (command_usable(command, in.t_s, &out_of_range)) {
      target << command->v_mps, command->w_radps;
      ++counters_.automatic_commands_applied;
    } else {
      out.faults |= kFaultWatchdog;
      out.faults |= out_of_range ? kFaultCommandRange : kFaultNone;
      emergency = true;
    }
  }

  // obstacle stop overrides every command
  if (!in.range_m.allFinite() || in.range_m.minCoeff() < l.obstacle_stop_m) {
    out.faults |= kFaultObstacle;
    target.setZero();
    emergency = true;
  }

  // motion limits: speed, then acceleration (emergency deceleration when stopping for a fault)
  target.x() = std::clamp(target.x(), -l.speed_limit_mps, l.speed_limit_mps);
  target.y() = std::clamp(target.y(), -l.yaw_rate_limit_radps, l.yaw_rate_limit_radps);
  const bool braking_v = std::abs(target.x()) < std::abs(setpoint_.x());
  const bool braking_w = std::abs(target.y()) < std::abs(setpoint_.y());
  const double a_v = emergency && braking_v ? l.emergency_decel_mps2 : l.accel_limit_mps2;
  const double a_w =
      emergency && braking_w ? l.yaw_emergency_decel_radps2 : l.yaw_accel_limit_radps2;
  bool lag_v = false, lag_w = false;
  setpoint_.x() = approach(setpoint_.x(), target.x(), a_v * dt, &lag_v);
  setpoint_.y() = approach(setpoint_.y(), target.y(), a_w * dt, &lag_w);
  // a setpoint held back from what was asked is a clip, unless stopping for a fault
  if (!emergency && (out.faults & kFaultJoystickNotNeutral) == 0) {
    out.faults |= lag_v ? kFaultAccelClipped : kFaultNone;
    out.faults |= lag_w ? kFaultYawAccelClipped : kFaultNone;
  }

  // loop overrun: this period's PWM is stop, and motion restarts from rest
  if (!(dt_s <= l.loop_overrun_s)) {
    out.faults |= kFaultOverrun;
    out.force_stop = true;
    setpoint_.setZero();
    ++counters_.overruns;
  }
  out.setpoint = setpoint_;
  return out;
}

}  // namespace wheeltwin::runtime
