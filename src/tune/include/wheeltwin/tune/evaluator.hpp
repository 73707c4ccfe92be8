// The tuning objective: a set of runs evaluated with given gains, in parallel, each run's
// cost the weighted sum of its metrics plus a penalty when it diverged or failed.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wheeltwin/batch/executor.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/tune/tune_spec.hpp"

namespace wheeltwin::tune {

/// One run of a set: what it was, how it ended, what it cost.
struct RunScore {
  std::string label;   ///< File stem, sweep and sample values ("t51 road.theta=2").
  std::string status;  ///< run::to_string of its status ("ok", "tipped", "diverged", ...).
  std::string cause;   ///< Why it failed (empty when ok).
  double cost = 0;     ///< Its objective term.
  double rms_position_error_m = 0;
  double final_position_error_m = 0;
};

/// Means over a set's runs of the metrics the objective uses, and each run.
struct SetScore {
  double objective = 0;  ///< Mean run cost.
  std::size_t runs = 0;
  std::size_t failed = 0;  ///< Runs not ok (diverged or error).
  double rms_position_error_m = 0;
  double rms_heading_error_rad = 0;
  double control_energy_J = 0;
  double torque_sign_changes_per_s = 0;
  double torque_saturation_time_s = 0;
  double peak_slip_ratio = 0;     ///< Mean of the larger wheel's peak slip ratio [-].
  std::vector<RunScore> per_run;  ///< In run order.
};

/// True when tuned scores no worse than def on a set: no higher objective and no more failed
/// runs (a run that fails with the tuned gains but not with the defaults is worse, whatever the
/// objective says).
bool not_worse(const SetScore& def, const SetScore& tuned) noexcept;

/// Cost of one run: weights . (rms position, rms heading, energy, chattering, saturation
/// time), NaN metrics counting as 0, plus weights.divergence unless the run is ok.
double run_cost(const run::RunResult& r, const ObjectiveWeights& weights);

/// Evaluates one run set with gain overrides; the models are loaded once at construction.
class Evaluator {
 public:
  /// plan: the runs; names: the tuned gains, in the order of every gains vector; jobs:
  /// worker threads per evaluation.
  Evaluator(const batch::RunPlan& plan, std::vector<std::string> names, ObjectiveWeights weights,
            int jobs);
  /// Runs every scenario with gains (names[i] = gains[i]); an empty vector keeps each
  /// scenario's own gains. Deterministic whatever jobs is.
  SetScore evaluate(const std::vector<double>& gains) const;

 private:
  const batch::RunPlan& plan_;
  std::vector<std::string> names_;
  ObjectiveWeights weights_;
  int jobs_;
  batch::ModelCache models_;
};

}  // namespace wheeltwin::tune
