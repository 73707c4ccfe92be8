// An observed SIL run of a fault scenario: the deployed loop of src/deploy (SilRuntime,
// DeployedDriver, run_twin) assembled here so that the tests can read, every control period,
// what the supervisor decided, what was written to the drive and the motor temperatures.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/deploy/deployed_driver.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/deploy/sil_runtime.hpp"
#include "wheeltwin/faults/fault_injector.hpp"
#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/run/recorder.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::faults::test {

/// What one control period saw and decided.
struct PeriodTrace {
  double t_s = 0.0;
  bool estop = false;                                      ///< E-stop input after the faults.
  bool command_sent = false;                               ///< The host's command arrived.
  runtime::SafetyOutput safety{};                          ///< The supervisor's decision.
  runtime::Actuation actuation{};                          ///< What the runtime wrote.
  Eigen::Vector2d motor_temp_C = Eigen::Vector2d::Zero();  ///< Thermal model at the period.
  bool latched = false;                                    ///< Over-temperature latch after it.
};

/// A finished observed run.
struct ObservedRun {
  sim::TwinResult twin{};
  std::vector<PeriodTrace> periods;     ///< One per control period, in order.
  std::vector<run::Row> rows;           ///< The log rows (run::Recorder).
  runtime::SafetyLimits limits{};       ///< The runtime's supervisor limits.
  std::uint64_t obstacle_contacts = 0;  ///< Physics steps with a chair-obstacle contact.
};

/// Runs scenario s (deploy.mode sil) observed. Throws std::runtime_error on set-up failure.
ObservedRun run_observed(const scenario::Scenario& s);

/// Stopping distance of rows from t_s on (run::compute_metrics with stop_from_s) [m].
double stopping_distance_from(const std::vector<run::Row>& rows, double t_s);

/// The scenario file scenarios/faults/<name>.
std::filesystem::path fault_scenario(const char* name);

}  // namespace wheeltwin::faults::test
