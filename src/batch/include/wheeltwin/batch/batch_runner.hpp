// `wheeltwin batch`: runs a plan's share on worker threads into DIR/runs/<id>/, skipping
// runs already complete (their summary.json exists and reads back), then writes the
// results files of the share from every run's summary.json.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "wheeltwin/batch/results.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/batch/shard.hpp"

namespace wheeltwin::batch {

/// How to run a batch.
struct BatchOptions {
  std::filesystem::path out_dir;            ///< DIR: runs/<id>/ and the results files.
  int jobs = 1;                             ///< Worker threads.
  Shard shard;                              ///< The share of the plan to run.
  bool quiet = false;                       ///< No progress output.
  const std::atomic<bool>* stop = nullptr;  ///< Set (by a signal) to stop starting runs.
};

/// What a batch did.
struct BatchOutcome {
  std::size_t in_shard = 0;      ///< Runs of the share.
  std::size_t already_done = 0;  ///< Complete before this call (resumed).
  std::size_t ran = 0;           ///< Run by this call.
  std::size_t failed = 0;        ///< Rows of the share whose status is not ok.
  /// Rows of the share that ended ok but failed an expectation: "id: names".
  std::vector<std::string> failed_expectations;
  bool interrupted = false;  ///< Stopped before every run of the share was complete.
  std::filesystem::path results_json;
};

/// The summary.json of a complete run in run_dir, or empty when the run is missing or
/// half-written (no summary, or one that does not parse).
std::optional<nlohmann::json> read_complete_run(const std::filesystem::path& run_dir);

/// Runs plan's share into opt.out_dir and writes its results (also when interrupted, with
/// the rows complete so far). Throws std::runtime_error on I/O failure of the results.
BatchOutcome run_batch(const RunPlan& plan, const BatchOptions& opt);

}  // namespace wheeltwin::batch
