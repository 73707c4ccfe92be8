// Whether the chair runtime can follow a scenario's reference as the host sends it: the body
// speeds at every control instant checked against the runtime configuration's limits, the
// way the safety supervisor applies them (commands beyond the speed or yaw-rate limit are
// rejected and the watchdog stops the chair; the setpoint moves at most at the acceleration
// limits; commands must come more often than the command timeout and the loop overrun). In
// velocity-command mode the runtime also has to reach the reference's poses from its speeds
// alone; in trajectory mode it receives the poses.
#pragma once

#include <string>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::deploy {

/// The verdict on one reference.
struct Feasibility {
  bool ok = true;
  double t_s = 0.0;    ///< First control instant the runtime would intervene [s] (when !ok).
  std::string limit;   ///< The configuration key it breaks, e.g. "safety.speed_limit_mps".
  double value = 0.0;  ///< What the reference asks there (speed, yaw rate, acceleration).
  double bound = 0.0;  ///< The limit's value.
  std::string what;    ///< One sentence: "v_r = 1.2 m/s is beyond safety.speed_limit_mps = 1".
  /// The runtime starts at rest: a reference that starts moving is reached after a ramp at
  /// the acceleration limits, ending here [s] (0: no ramp). Not an infeasibility.
  double start_ramp_end_s = 0.0;
  /// How far the runtime's setpoint falls behind the reference over that ramp [m]: in
  /// velocity-command mode the runtime integrates its own reference from the setpoint, so
  /// this lag stays; in trajectory mode the law catches up with the received pose.
  double start_ramp_lag_m = 0.0;
};

/// The runtime receives body speeds only (velocity-command mode) and integrates its own
/// reference pose from them: a reference pose further than this from where its speeds lead,
/// starting from the chair's initial pose, cannot be followed [m].
inline constexpr double kPoseReachTolerance_m = 0.02;

/// Checks reference over [0, duration_s] at rate_hz against config's loop and safety limits,
/// and, unless trajectory_mode, that its speeds lead from start_pose_P (the chair's initial
/// pose of P) along its poses within kPoseReachTolerance_m. Set-up only.
Feasibility check_feasibility(const control::ReferenceTrajectory& reference, double duration_s,
                              double rate_hz, const runtime::RuntimeConfig& config,
                              const Eigen::Vector3d& start_pose_P, bool trajectory_mode);

/// The scenario's reference against the configuration it deploys with (deployed_config), in
/// its command mode (command_mode).
Feasibility check_feasibility(const scenario::Scenario& s,
                              const control::ReferenceTrajectory& reference);

/// The located error of an infeasible reference: the scenario file, the `reference` key's
/// line, the first instant, the limit and the configuration file.
input::Issue feasibility_issue(const scenario::Scenario& s, const Feasibility& f);

/// For `run --deploy` and `validate`: builds s's reference and checks it unless
/// deploy.allow_limited; throws input::SetupError (located) when infeasible,
/// std::runtime_error when the configuration or the reference cannot be built.
void require_feasible(const scenario::Scenario& s);

}  // namespace wheeltwin::deploy
