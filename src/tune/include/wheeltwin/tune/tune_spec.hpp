// A tuning file: the scenario set to tune on, a held-out set, the gains with bounds, the
// objective's weights, the algorithm, its budget and the seed.
//
//   name: slip_t51
//   scenarios: [t51_tuning.yaml]     # files or folders, relative to this file; may sweep
//   held_out: [t51_held_out.yaml]    # optional: checked, never tuned on
//   gains:                           # gains of the scenarios' law, with bounds
//     k1: {min: 0.5, max: 60}        # optional start: (default: the scenario's value)
//   objective: {position_rms: 1, heading_rms: 0.2, energy: 0, chattering: 0,
//               saturation: 0.1, divergence: 10}
//   algorithm: sbplx                 # bobyqa | sbplx | crs2 | isres | esch
//   budget: 60                       # objective evaluations
//   seed: 1
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/batch/run_plan.hpp"

namespace wheeltwin::tune {

/// One tuned gain.
struct TunedGain {
  std::string name;
  double min = 0, max = 0;  ///< Bounds (inside the law's GainSpec range).
  double start = 0;         ///< Start value: given, else the first scenario's (or the law default).
};

/// Weights of the objective; each run's cost is the weighted sum of its metrics, the
/// tuning objective the mean over the runs.
struct ObjectiveWeights {
  double position_rms = 1.0;  ///< Per metre of RMS position error [1/m].
  double heading_rms = 0.0;   ///< Per radian of RMS heading error [1/rad].
  double energy = 0.0;        ///< Per joule of control energy [1/J].
  double chattering = 0.0;    ///< Per torque sign change per second [s].
  double saturation = 0.0;    ///< Per second at the torque limit [1/s].
  double divergence = 10.0;   ///< Per diverged or failed run.
};

/// A whole tuning file.
struct TuneSpec {
  std::string name;
  std::filesystem::path file;
  std::string law;  ///< The law of every tuning scenario.
  std::vector<TunedGain> gains;
  ObjectiveWeights weights;
  std::string algorithm = "sbplx";
  int budget = 60;
  std::uint64_t seed = 0;
  batch::RunPlan tuning;    ///< The expanded tuning set.
  batch::RunPlan held_out;  ///< The expanded held-out set (may be empty).
};

/// Algorithm names accepted in tuning files.
const std::vector<std::string>& algorithm_names();

/// Loads and validates a tuning file and expands its scenario sets. Throws
/// input::SetupError ("file:line:col: key = value: rule") or std::runtime_error.
TuneSpec load_tune_spec(const std::filesystem::path& path);

}  // namespace wheeltwin::tune
