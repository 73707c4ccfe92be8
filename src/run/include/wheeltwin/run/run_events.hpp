// The events of a run: what the chair runtime's safety supervisor did (deployed runs) and
// where the chair collided, each with its time, kind, cause and what explains it (a scripted
// fault, the road's obstacles, the start from rest, or nothing).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "wheeltwin/deploy/intervention_log.hpp"
#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::run {

/// One event of a run.
struct RunEvent {
  double t_s = 0.0;          ///< When it began, twin time [s].
  double end_s = -1;         ///< When it ended [s]; negative: it lasted to the end of the run.
  std::string kind;          ///< watchdog_stop, command_out_of_range, accel_clipped,
                             ///< yaw_accel_clipped, obstacle_stop, sensor_fault, estop,
                             ///< over_temperature, overrun, or collision.
  std::string cause;         ///< What happened, with the numbers and the limit.
  std::string explained_by;  ///< The scripted fault, road obstacle or start that explains
                             ///< it; empty: nothing does (the run is limited or collided).
  std::string bodies;        ///< collision: "chair geom (body) against other geom".
  double peak_force_N = std::numeric_limits<double>::quiet_NaN();  ///< collision [N].
};

/// The supervisor's interventions as events, each explained where the scenario explains it:
/// a scripted fault of a matching target from its onset on (command: watchdog stops, rejected
/// and clipped commands; estop; motor and temperature: over-temperature; encoder, ahrs,
/// range, temperature: sensor faults; range: obstacle stops), the road's obstacles (obstacle
/// stops), and for clipped commands a ramp that begins within kRampGrace_periods control
/// periods of the start ramp's end or of another intervention's end (the setpoint catching up
/// with the reference after a stop). limits are the runtime's.
std::vector<RunEvent> supervisor_events(const std::vector<deploy::Intervention>& intervals,
                                        const scenario::Scenario& s,
                                        const runtime::SafetyLimits& limits,
                                        double start_ramp_end_s);

/// Control periods after a stop (or the start ramp) within which a clipped command counts as
/// the setpoint catching up.
inline constexpr int kRampGrace_periods = 3;

/// The first event that nothing explains, or nullptr.
const RunEvent* first_unexplained(const std::vector<RunEvent>& events, const char* kind_or_null,
                                  bool collisions) noexcept;

/// One line for the console and the run's cause: "t = 1.700 s: watchdog_stop: ...".
std::string describe(const RunEvent& e);

}  // namespace wheeltwin::run
