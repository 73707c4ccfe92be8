// A scenario run through the chair runtime (deploy.mode sil or hil): the runtime
// configuration it runs, the runtime port, the deployed driver, and the twin loop.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/deploy/fault_hook.hpp"
#include "wheeltwin/deploy/hil_runtime.hpp"
#include "wheeltwin/deploy/intervention_log.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/scenario/scenario.hpp"
#include "wheeltwin/sim/twin_loop.hpp"

namespace wheeltwin::deploy {

/// Options of a deployed run.
struct DeployOptions {
  HilOptions hil{};
  runtime::FlightRecorder* recorder = nullptr;  ///< Open: every period is logged into it.
  sim::CollisionMonitor* collisions = nullptr;  ///< Observes every physics step (may be null).
  const std::atomic<bool>* stop = nullptr;      ///< Set: end the run at the next log instant.
};

/// How a deployed run went.
struct DeployedRun {
  sim::TwinResult twin{};                   ///< The loop's outcome (when error is empty).
  std::string error;                        ///< Non-empty: the runtime could not be brought up.
  control::PlatformParams platform{};       ///< The runtime's platform (its configuration).
  HilStats hil{};                           ///< Link figures (HIL only).
  std::string controller_exit;              ///< How the HIL controller ended, with its output.
  std::string report;                       ///< One line: mode, link figures, the controller's end.
  runtime::SafetyLimits safety{};           ///< The runtime's safety limits (its configuration).
  std::vector<Intervention> interventions;  ///< What the safety supervisor did, in order.
  std::size_t interventions_dropped = 0;    ///< Interventions beyond the log's capacity.
  Feasibility feasibility{};  ///< The reference against the runtime's limits, before the run.
};

/// The runtime configuration file used when a scenario names none: chair/config/chair.yaml of
/// the source tree ($WHEELTWIN_CONFIG_DIR/chair.yaml when that is set).
std::filesystem::path default_config_path();

/// The configuration a deployed scenario runs: deploy.config (default_config_path() when
/// empty) with the scenario's controller on top (law, gains, rate, torque and slew limits;
/// the file's controller section is not used; with deploy.config_as_is the file alone, whose
/// loop.rate_hz must be the scenario's controller.rate_hz). Throws input::SetupError for an
/// invalid file and std::runtime_error for a controller the runtime cannot run (state_source
/// oracle).
runtime::RuntimeConfig deployed_config(const scenario::Scenario& s);

/// The chair motors of s's plant: the configured motor model (deployed_config(s).motor) with
/// plant.motor_constant_scale on its torque and back-EMF constants. The twin's motors
/// (ChairIo) run on it; the runtime keeps the configured one.
runtime::MotorParams plant_motor(const scenario::Scenario& s,
                                 const runtime::MotorParams& configured);

/// What the host sends the runtime in s's deployed run: s.deploy.command when given, else
/// trajectory, or velocity when a command fault other than `off` is scripted.
scenario::DeployCommand command_mode(const scenario::Scenario& s);

/// The reference of a deployed scenario: s.reference with the planner's yaw caps
/// (limits.w_max_radps, limits.w_dot_max_radps2) the scenario leaves open set to the runtime
/// configuration's safety.yaw_rate_limit_radps and safety.yaw_accel_limit_radps2, so plans
/// stay within what the runtime follows. Other scenarios' references are returned as they are.
scenario::ReferenceSpec deployed_reference(const scenario::Scenario& s);

/// Runs s through the runtime (s.deploy.mode "sil" or "hil") on sim, which the caller has
/// reset to the initial pose; samples go to sink, faults through hook (may be null).
/// Set-up failures, and a reference the runtime's limits cannot follow (unless
/// deploy.allow_limited), are returned in DeployedRun::error, never thrown.
DeployedRun run_deployed(const scenario::Scenario& s, sim::Simulation& sim,
                         const control::ReferenceTrajectory& reference, sim::SampleSink& sink,
                         FaultHook* hook, const DeployOptions& options = {});

}  // namespace wheeltwin::deploy
