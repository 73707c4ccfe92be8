#include "wheeltwin/batch/run_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <map>
#include <numeric>
#include <string>

#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/timeseries_columns.hpp"
#include "wheeltwin/scenario/run_bounds.hpp"

namespace wheeltwin::batch {
namespace {

// a count or a time as a whole number up to 1e12, else in 4 significant digits
std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v == std::floor(v) && v < 1e12 ? "%.0f" : "%.4g", v);
  return buf;
}

// a size in bytes, kB, MB, GB or TB (powers of 1000)
std::string size_text(double bytes) {
  static const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  std::size_t u = 0;
  while (bytes >= 1000.0 && u + 1 < std::size(units)) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

void add_to(RunCost& sum, RunCost& most, const RunCost& c) {
  sum.simulated_s += c.simulated_s;
  sum.physics_steps += c.physics_steps;
  sum.log_rows += c.log_rows;
  sum.rate_rows += c.rate_rows;
  sum.timeseries_bytes += c.timeseries_bytes;
  sum.replay_bytes += c.replay_bytes;
  sum.video_frames += c.video_frames;
  most.simulated_s = std::max(most.simulated_s, c.simulated_s);
  most.physics_steps = std::max(most.physics_steps, c.physics_steps);
  most.log_rows = std::max(most.log_rows, c.log_rows);
  most.rate_rows = std::max(most.rate_rows, c.rate_rows);
  most.timeseries_bytes = std::max(most.timeseries_bytes, c.timeseries_bytes);
  most.replay_bytes = std::max(most.replay_bytes, c.replay_bytes);
  most.video_frames = std::max(most.video_frames, c.video_frames);
}

}  // namespace

RunCost project_run(const scenario::Scenario& s, int nq, const VideoCost& video) {
  RunCost c;
  c.simulated_s = s.duration_s;
  // the twin loop's schedule: steps 0..n, a row every log_every steps
  const double dt = s.physics.timestep_s;
  c.physics_steps = std::round(s.duration_s / dt);
  const double log_every = std::max(1.0, std::round(1.0 / (s.log.rate_hz * dt)));
  c.log_rows = std::floor(c.physics_steps / log_every) + 1.0;
  c.rate_rows = s.log.rate_hz * s.duration_s;

  // timeseries.csv: the header, then per row every column a number (ctrl_status an int)
  // (the traction stage's and the EKF's columns counted as if they ran: an upper bound)
  std::size_t columns = 0;
  double header = 0;
  for (const std::span<const run::TimeseriesColumn> group :
       {run::timeseries_columns(), run::traction_columns(), run::estimate_columns()}) {
    for (const run::TimeseriesColumn& column : group) {
      header += static_cast<double>(std::strlen(column.name)) + 1;
      ++columns;
    }
  }
  const double row = static_cast<double>(columns - 1) * kMaxCellBytes + 12.0;
  c.timeseries_bytes = header + c.log_rows * row;
  // replay.csv: t_s and qpos_0..qpos_{nq-1}
  double replay_header = 3.0 + 1.0;
  for (int i = 0; i < nq; ++i) replay_header += 6.0 + static_cast<double>(std::to_string(i).size());
  c.replay_bytes = replay_header + c.log_rows * static_cast<double>(nq + 1) * kMaxCellBytes;

  if (video.enabled) {
    const double from = video.from_s < 0 ? 0.0 : std::min(video.from_s, s.duration_s);
    const double to = video.to_s < 0 ? s.duration_s : std::min(video.to_s, s.duration_s);
    c.video_frames = to >= from ? std::floor((to - from) * video.fps) + 1.0 : 0.0;
  }
  return c;
}

PlanCost project_share(const RunPlan& plan, const std::vector<std::size_t>& indices,
                       const VideoCost& video) {
  PlanCost cost;
  std::map<std::string, int> nq_of;             // by model path
  std::map<std::string, std::size_t> per_file;  // runs by scenario file
  for (std::size_t i : indices) {
    const RunSpec& r = plan.runs.at(i);
    const std::string model = r.scenario.model.string();
    auto it = nq_of.find(model);
    if (it == nq_of.end()) {
      it = nq_of.emplace(model, model::load_chair_model(r.scenario.model).model->nq).first;
    }
    add_to(cost.total, cost.largest, project_run(r.scenario, it->second, video));
    cost.largest_file_runs = std::max(cost.largest_file_runs, ++per_file[r.file]);
    ++cost.runs;
  }
  cost.small_files_bytes = kSmallFilesBytes * static_cast<double>(cost.runs);
  if (video.enabled) {
    cost.video_width = video.width;
    cost.video_height = video.height;
  }
  return cost;
}

PlanCost project_plan(const RunPlan& plan, const VideoCost& video) {
  std::vector<std::size_t> every(plan.runs.size());
  std::iota(every.begin(), every.end(), std::size_t{0});
  return project_share(plan, every, video);
}

std::vector<std::string> describe_cost(const PlanCost& c, const std::string& indent) {
  std::vector<std::string> out;
  out.push_back(indent + "dry run: " + std::to_string(c.runs) +
                (c.runs == 1 ? " run, " : " runs, ") + g(c.total.simulated_s) + " s simulated, " +
                g(c.total.physics_steps) + " physics steps, " + g(c.total.log_rows) + " log rows");
  out.push_back(indent + "projected output: at most " + size_text(c.output_bytes()) +
                " (timeseries.csv " + size_text(c.total.timeseries_bytes) + ", replay.csv " +
                size_text(c.total.replay_bytes) + ", summary.json and road.json " +
                size_text(c.small_files_bytes) + " allowed)");
  if (c.total.video_frames > 0) {
    out.push_back(indent + "videos: " + g(c.total.video_frames) + " frames of " +
                  std::to_string(c.video_width) + "x" + std::to_string(c.video_height) +
                  " (video.mp4 size not projected: the encoder decides)");
  }
  out.push_back(indent + "caps: runs " + std::to_string(c.largest_file_runs) + " of " +
                g(static_cast<double>(kMaxRunsPerFile)) +
                " per file (sweep points x monte_carlo.count); physics steps " +
                g(c.largest.physics_steps) + " of " + g(scenario::kMaxPhysicsSteps) +
                " per run (duration_s / physics.timestep_s); log rows " + g(c.largest.rate_rows) +
                " of " + g(scenario::kMaxLogRows) + " per run (log.rate_hz * duration_s)");
  return out;
}

}  // namespace wheeltwin::batch
