#include "wheeltwin/run/run_events.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace wheeltwin::run {
namespace {

__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
  char line[320];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(line, sizeof line, fmt, args);
  va_end(args);
  return line;
}

// what the supervisor did, in words, with the limit in the configuration's key
std::string cause_of(const deploy::Intervention& iv, const runtime::SafetyLimits& l) {
  switch (iv.bit) {
    case runtime::kFaultEstop:
      return "e-stop pressed: PWM stop, drive power off";
    case runtime::kFaultOverTemperature:
      return format(
          "a motor reached safety.over_temperature_C = %.4g deg C (or its reading was "
          "unusable): drive power off until the local reset",
          l.over_temperature_C);
    case runtime::kFaultObstacle:
      return format(
          "a range below safety.obstacle_stop_m = %.4g m: braking to rest at "
          "safety.emergency_decel_mps2 = %.4g m/s^2",
          l.obstacle_stop_m, l.emergency_decel_mps2);
    case runtime::kFaultWatchdog:
      return format(
          "no fresh valid command within safety.command_timeout_s = %.4g s: braking "
          "to rest within safety.watchdog_stop_s = %.4g s",
          l.command_timeout_s, l.watchdog_stop_s);
    case runtime::kFaultOverrun:
      return format("the loop did not run for safety.loop_overrun_s = %.4g s: PWM stop",
                    l.loop_overrun_s);
    case runtime::kFaultSensor:
      return "implausible sensor reading: PWM stop, drive power off until the local reset";
    case runtime::kFaultAccelClipped:
      return format(
          "the speed setpoint lags the command: it changes at most at "
          "safety.accel_limit_mps2 = %.4g m/s^2",
          l.accel_limit_mps2);
    case runtime::kFaultYawAccelClipped:
      return format(
          "the yaw-rate setpoint lags the command: it changes at most at "
          "safety.yaw_accel_limit_radps2 = %.4g rad/s^2",
          l.yaw_accel_limit_radps2);
    case runtime::kFaultCommandRange:
      return iv.yaw ? format(
                          "command w = %.6g rad/s beyond safety.yaw_rate_limit_radps = %.4g: "
                          "rejected (the watchdog stops the chair)",
                          iv.value, iv.limit)
                    : format(
                          "command v = %.6g m/s beyond safety.speed_limit_mps = %.4g: "
                          "rejected (the watchdog stops the chair)",
                          iv.value, iv.limit);
    case runtime::kFaultReferenceDry:
      return "the host's reference samples ran out (trajectory mode): braking to rest as for "
             "the watchdog; the trajectory resumes, re-anchored where the chair stands, when "
             "its samples cover the time again";
    default:
      return "unknown intervention";
  }
}

// the fault targets that explain an intervention kind
bool target_explains(const std::string& target, std::uint32_t bit) {
  using namespace runtime;
  if (target == "command")
    return (bit & (kFaultWatchdog | kFaultCommandRange | kFaultAccelClipped |
                   kFaultYawAccelClipped | kFaultReferenceDry)) != 0;
  if (target == "estop") return bit == kFaultEstop;
  if (target == "motor") return bit == kFaultOverTemperature;
  if (target == "temperature") return bit == kFaultOverTemperature || bit == kFaultSensor;
  if (target == "range") return bit == kFaultObstacle || bit == kFaultSensor;
  if (target == "encoder" || target == "ahrs") return bit == kFaultSensor;
  return false;
}

}  // namespace

std::vector<RunEvent> supervisor_events(const std::vector<deploy::Intervention>& intervals,
                                        const scenario::Scenario& s,
                                        const runtime::SafetyLimits& limits,
                                        double start_ramp_end_s) {
  const double period_s = 1.0 / s.controller.rate_hz;
  const double grace_s = (kRampGrace_periods + 0.5) * period_s;
  std::vector<RunEvent> out;
  out.reserve(intervals.size());
  for (const deploy::Intervention& iv : intervals) {
    RunEvent e;
    e.t_s = iv.start_s;
    e.end_s = iv.end_s;
    e.kind = runtime::fault_name(iv.bit);
    e.cause = cause_of(iv, limits);
    for (const scenario::FaultSpec& f : s.faults) {
      if (target_explains(f.target, iv.bit) &&
          iv.start_s >= f.start_s - scenario::kFaultTimeEps_s) {
        e.explained_by = "fault " + f.target + "." + f.kind + format(" from t = %.3f s", f.start_s);
        break;
      }
    }
    if (e.explained_by.empty() && iv.bit == runtime::kFaultObstacle && !s.road.obstacles.empty())
      e.explained_by = "road.obstacles";
    const bool clip =
        (iv.bit & (runtime::kFaultAccelClipped | runtime::kFaultYawAccelClipped)) != 0;
    if (e.explained_by.empty() && clip) {
      if (iv.start_s <= start_ramp_end_s + grace_s) {
        e.explained_by = "the start from rest (the reference starts moving)";
      } else {
        // catching up after another intervention ended
        for (const deploy::Intervention& other : intervals) {
          const bool other_clip =
              (other.bit & (runtime::kFaultAccelClipped | runtime::kFaultYawAccelClipped)) != 0;
          if (other_clip || other.end_s < 0.0) continue;
          if (iv.start_s >= other.end_s - 1e-9 && iv.start_s <= other.end_s + grace_s) {
            e.explained_by = std::string("the ramp back after ") + runtime::fault_name(other.bit);
            break;
          }
        }
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

const RunEvent* first_unexplained(const std::vector<RunEvent>& events, const char* kind_or_null,
                                  bool collisions) noexcept {
  const RunEvent* first = nullptr;
  for (const RunEvent& e : events) {
    if (!e.explained_by.empty() || (e.kind == "collision") != collisions) continue;
    if (kind_or_null != nullptr && e.kind != kind_or_null) continue;
    // at the same instant, the cause (a rejected command) names it better than the stop
    if (first == nullptr || e.t_s < first->t_s ||
        (e.t_s == first->t_s && first->kind == "watchdog_stop"))
      first = &e;
  }
  return first;
}

std::string describe(const RunEvent& e) {
  std::string s = format("t = %.3f s", e.t_s);
  if (e.end_s >= 0.0) s += format("-%.3f s", e.end_s);
  s += ": " + e.kind + ": " + e.cause;
  if (!e.bodies.empty()) s += " (" + e.bodies + ")";
  if (!e.explained_by.empty()) s += " [explained by " + e.explained_by + "]";
  return s;
}

}  // namespace wheeltwin::run
