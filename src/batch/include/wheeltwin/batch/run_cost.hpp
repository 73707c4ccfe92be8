// What a plan will cost before it runs (`validate --dry-run`, `batch --dry-run`): runs,
// simulated time, physics steps, logged rows and an upper bound on the files the runs write,
// each set against its cap. Wall time is not projected: it depends on the machine and its
// load, while the physics steps are the work itself.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "wheeltwin/batch/run_plan.hpp"

namespace wheeltwin::batch {

/// Bytes that the text of one logged number can take ("%.17g": a sign, 17 digits, a point
/// and "e-308") with its separator.
inline constexpr double kMaxCellBytes = 25.0;
/// Bytes allowed for a run's summary.json and road.json together (typically 2 to 4 kB;
/// events and road patches add to them, so this part is an allowance, not a bound).
inline constexpr double kSmallFilesBytes = 16384.0;

/// Video frames requested with the runs (batch --video).
struct VideoCost {
  bool enabled = false;
  double fps = 30.0;
  int width = 1280, height = 720;
  double from_s = -1.0, to_s = -1.0;  ///< Window [s]; negative: the run's start or end.
};

/// The projected cost of one run.
struct RunCost {
  double simulated_s = 0;       ///< duration_s.
  double physics_steps = 0;     ///< duration_s / physics.timestep_s, rounded.
  double log_rows = 0;          ///< Rows of timeseries.csv and replay.csv.
  double rate_rows = 0;         ///< log.rate_hz * duration_s: what the log-rows cap counts.
  double timeseries_bytes = 0;  ///< Upper bound on timeseries.csv.
  double replay_bytes = 0;      ///< Upper bound on replay.csv (nq + 1 columns).
  double video_frames = 0;      ///< Frames of video.mp4 (0 without video).
};

/// The projected cost of a plan (or of a share of it).
struct PlanCost {
  std::size_t runs = 0;
  std::size_t largest_file_runs = 0;  ///< Runs of the file that expands to the most.
  RunCost total;                      ///< Sums over the runs.
  RunCost largest;                    ///< Per-run maxima (what the per-run caps see).
  double small_files_bytes = 0;       ///< kSmallFilesBytes per run.
  int video_width = 0, video_height = 0;
  double output_bytes() const {
    return total.timeseries_bytes + total.replay_bytes + small_files_bytes;
  }
};

/// The cost of one run of s whose model has nq position coordinates.
RunCost project_run(const scenario::Scenario& s, int nq, const VideoCost& video = {});

/// The cost of the runs of plan at indices (a share); loads each distinct model once for
/// its nq. Throws std::runtime_error when a model cannot be loaded.
PlanCost project_share(const RunPlan& plan, const std::vector<std::size_t>& indices,
                       const VideoCost& video = {});
/// The cost of every run of plan.
PlanCost project_plan(const RunPlan& plan, const VideoCost& video = {});

/// The lines `--dry-run` prints: the totals, the projected output and each cap with the value
/// it sees and its rule, indented by indent.
std::vector<std::string> describe_cost(const PlanCost& cost, const std::string& indent = "  ");

}  // namespace wheeltwin::batch
