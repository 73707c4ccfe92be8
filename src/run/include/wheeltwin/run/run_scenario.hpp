// One run of a scenario: model, contact, controller and reference from the scenario, the
// twin loop, then metrics and the files of the run directory.
#pragma once

#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/deploy/hil_runtime.hpp"
#include "wheeltwin/deploy/logged_actuation_driver.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/run/recorder.hpp"
#include "wheeltwin/run/reference_limits.hpp"
#include "wheeltwin/run/run_events.hpp"
#include "wheeltwin/run/traction_metrics.hpp"
#include "wheeltwin/scenario/scenario.hpp"
#include "wheeltwin/sim/simulation.hpp"

namespace wheeltwin::run {

/// How a run ended: the one list of run statuses (summary.json's "status", batch results).
/// ok; diverged (numerical: NaN, MuJoCo bad qpos/qvel/qacc); tipped (the chair went over,
/// a physical outcome); error (the run could not be set up); limited (deployed: the chair
/// runtime's safety supervisor intervened where no scripted fault explains it, so the run
/// is not the one asked for); collided (the chair hit an obstacle or a ramp's side, and the
/// scenario does not expect it).
enum class RunStatus { kOk, kDiverged, kTipped, kError, kLimited, kCollided, kInterrupted };
const char* to_string(RunStatus s) noexcept;
/// Every status, in the order of the enum.
inline constexpr RunStatus kAllRunStatuses[] = {
    RunStatus::kOk,      RunStatus::kDiverged, RunStatus::kTipped,     RunStatus::kError,
    RunStatus::kLimited, RunStatus::kCollided, RunStatus::kInterrupted};

/// Everything a run produced, in memory.
struct RunResult {
  RunStatus status = RunStatus::kOk;
  std::string cause;         ///< Empty when ok.
  double t_end_s = 0.0;      ///< Simulated time reached [s].
  double wall_time_s = 0.0;  ///< Wall-clock time of the loop [s].
  Metrics metrics;
  TractionMetrics traction;      ///< The traction stage's metrics (present when it ran).
  EstimationMetrics estimation;  ///< The EKF's estimation errors (present when it ran).
  std::vector<Check> checks;
  long control_errors = 0;
  Recorder recorder;  ///< The log: its rows in memory, or the files it streams.
  std::string model_path;
  std::string contact_model;
  control::PlatformParams nominal;         ///< Parameters the controller was configured with.
  control::PlatformParams plant_platform;  ///< The simulated chair's (plant keys applied).
  std::string deploy_report;               ///< SIL/HIL: one line on the runtime's side of the run.
  deploy::HilStats hil;                    ///< HIL: what the link did (zeros otherwise).
  std::string flight_log_report;           ///< With a flight log: its files, records and losses.
  std::vector<RunEvent> events;            ///< Supervisor interventions and collisions, by time.
  deploy::Feasibility feasibility;  ///< Deployed: the reference against the runtime's limits.
  /// The reference against the road's friction and the chair's load margins (NaN values
  /// when the model lacks the casters the load-transfer model needs).
  ReferenceLimits reference_limits{NAN, NAN, true, -1.0};
  bool reference_limits_known = false;
};

/// Plant changes the scenario asks for (the key of a distinct shared model).
model::PlantChanges plant_changes(const scenario::Scenario& s);

/// Loads the plant the scenario runs on: the model with plant_changes(s), prepared for the
/// road's contact model (normal-only drive-wheel contact for tyre models, slope). Throws
/// std::runtime_error naming the file on failure.
model::ChairModel load_plant(const scenario::Scenario& s);

/// The reference trajectory the scenario describes.
std::unique_ptr<control::ReferenceTrajectory> make_reference(const scenario::Scenario& s);

/// The chair's ControlLoop configuration for scenario s: the nominal platform, rates and
/// limits, the state source and the estimator (the EKF with the road's tyre, the assumed theta
/// as its prior and the IMU site's position on plant).
control::LoopConfig loop_config(const scenario::Scenario& s, const model::ChairModel& plant,
                                const control::PlatformParams& nominal);

/// Runs scenario s on plant (loaded with plant_changes(s)); nominal is the controller's
/// model of the chair (the unmodified model's platform). Never throws for numerical
/// problems: those end the run with status diverged. A non-empty flight_log (file or
/// directory) records every control period in the runtime's flight-log format
/// (docs/log-format.md).
/// How one run is run, besides its scenario.
struct RunOptions {
  std::string flight_log;                   ///< A flight-log file or folder (empty: none).
  const std::atomic<bool>* stop = nullptr;  ///< Set: end the run now, keeping its outputs.
  /// Replaces the scenario's reference (a replay's logged reference); not owned.
  const control::ReferenceTrajectory* reference = nullptr;
  /// Open-loop replay: this logged actuation drives the plant instead of the controller
  /// (deploy.mode is not used); motor is the runtime's DC motor model it goes through.
  const deploy::LoggedActuation* open_loop = nullptr;
  runtime::MotorParams open_loop_motor{};
  /// Set: the chair starts in this motion at the initial pose instead of at rest (segments of
  /// a log replayed from their logged state).
  std::optional<sim::StartMotion> start_motion{};
  /// Non-empty: timeseries.csv and replay.csv are streamed into this folder as the run goes
  /// (write_run_outputs() then puts them in place) and no row is kept in memory; empty: the
  /// rows are kept in RunResult::recorder.
  std::filesystem::path stream_dir;
};

RunResult run_scenario(const scenario::Scenario& s, const model::ChairModel& plant,
                       const control::PlatformParams& nominal, const RunOptions& options = {});

/// Loads the models and runs s (convenience for one run).
RunResult run_scenario(const scenario::Scenario& s, const RunOptions& options = {});

}  // namespace wheeltwin::run
