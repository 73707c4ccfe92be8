// `wheeltwin tune`: NLopt's derivative-free algorithms (local BOBYQA, SBPLX; global CRS2,
// ISRES, ESCH) over the tuned gains scaled to [0, 1], the objective evaluated on the tuning
// set in parallel; reproducible from the file's seed (nlopt::srand).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "wheeltwin/tune/evaluator.hpp"
#include "wheeltwin/tune/tune_spec.hpp"

namespace wheeltwin::tune {

/// One objective evaluation.
struct Evaluation {
  int index = 0;
  std::vector<double> gains;  ///< In TuneSpec::gains order.
  SetScore score;
};

/// What a tuning produced.
struct TuneResult {
  std::vector<Evaluation> history;
  std::vector<double> best_gains;  ///< Lowest objective seen.
  double best_objective = 0;
  std::vector<double> default_gains;          ///< The scenarios' own values of the tuned gains.
  SetScore default_tuning, tuned_tuning;      ///< On the tuning set.
  SetScore default_held_out, tuned_held_out;  ///< On the held-out set (runs = 0 without one).
  std::string stop_reason;                    ///< NLopt's result or error.
};

/// Tunes spec's gains with jobs worker threads; on_evaluation (may be empty) sees each
/// evaluation as it finishes. Never throws for run failures (they are penalised).
TuneResult tune(const TuneSpec& spec, int jobs,
                const std::function<void(const Evaluation&)>& on_evaluation);

/// Writes history.csv, best_gains.yaml (a gains file: law and gains), report.md and
/// report.json into dir. Throws std::runtime_error on I/O failure.
void write_tune_outputs(const std::filesystem::path& dir, const TuneSpec& spec,
                        const TuneResult& result);

}  // namespace wheeltwin::tune
