// The dynamic stability test set after ISO 7176-2 (docs/stability.md): scenario files run
// through the chair runtime (SIL) with a runtime configuration's controller and limits,
// each run scored on the wheel-lift scale (run/wheel_lift.hpp) and tabulated.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/run/wheel_lift.hpp"

namespace wheeltwin::batch {

/// The overrides that make every test run as on the chair: deploy.mode sil with config (an
/// absolute path; empty: deploy::default_config_path()), the configuration's controller (law,
/// gains) and loop limits (rate, torque, slew), and gains_file (empty: none) layered on top
/// as wheeltwin-controller --gains does. Throws input::SetupError or std::runtime_error
/// naming the file for a bad configuration or gains file.
Values stability_overrides(const std::filesystem::path& config,
                           const std::filesystem::path& gains_file);

/// Per logged row and ground wheel: whether the wheel's centre is within its radius plus
/// kTransitionMargin_m (horizontally) of an edge of one of road's obstacles or ramps, where
/// a loss of contact is a surface transition, not wheel lift.
inline constexpr double kTransitionMargin_m = 0.05;
std::vector<std::array<bool, 4>> step_transitions(const scenario::RoadSpec& road,
                                                  const std::vector<run::Row>& rows,
                                                  const double wheel_radius_m[4]);

/// The load trace of a finished run from the scenario's expect.from_s on (the phase the test
/// scores: a stop test from just before the stop, not its start from rest).
run::LoadTrace load_trace(const run::RunResult& r, const scenario::Scenario& s,
                          const model::ChairModel& plant);

/// One scored test.
struct StabilityRow {
  std::string test;      ///< The scenario's name.
  std::string file;      ///< Its file.
  std::string variant;   ///< The file's sweep values besides the slope ("" when none).
  double slope_deg = 0;  ///< road.slope.angle_deg.
  std::string run_dir;   ///< Relative to the output folder.
  std::string status;    ///< The run's status.
  std::string cause;
  run::LiftScore score;
};

/// Writes stability.csv, stability.json and stability.md (a table per test and slope) into
/// out. Throws std::runtime_error naming the file on I/O failure.
void write_stability_table(const std::vector<StabilityRow>& rows, const std::filesystem::path& out);

/// The indices of the worst n rows: lowest score first, then the longest wheel lift, then
/// the lowest minimum load.
std::vector<std::size_t> worst_rows(const std::vector<StabilityRow>& rows, std::size_t n);

}  // namespace wheeltwin::batch
