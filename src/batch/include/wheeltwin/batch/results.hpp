// The results of a batch: one row per run (id, sweep and sample values, status, metrics),
// aggregates per sweep point (mean and max over samples), and their files results.csv,
// results.json and points.csv. Rows hold only deterministic values (no wall-clock times),
// so a batch gives the same files whatever --jobs, resumes or shards.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "wheeltwin/batch/run_plan.hpp"

namespace wheeltwin::batch {

/// One run's row.
struct ResultRow {
  std::string id;
  std::string file;
  std::string scenario;  ///< Scenario name.
  int point = 0;
  int sample = -1;
  Values sweep_values;
  Values sample_values;
  std::string status;  ///< ok | diverged | error.
  std::string cause;
  bool expectations_met = false;    ///< The run ended ok and met every expectation.
  std::string failed_expectations;  ///< Names of the failed expectations, ", " joined.
  std::vector<std::pair<std::string, double>> metrics;  ///< By name, sorted; NaN when absent.

  /// The run ended ok but failed an expectation.
  bool failed_expectation() const { return status == "ok" && !expectations_met; }
};

/// Aggregates of one sweep point over its samples (ok runs, finite values only).
struct PointAggregate {
  std::string file;
  std::string scenario;
  int point = 0;
  Values sweep_values;
  int runs = 0;
  int ok = 0;
  int expectations_met = 0;  ///< Runs that ended ok and met every expectation.
  std::vector<std::string> metric_names;
  std::vector<double> mean, max;  ///< NaN when no ok run has the metric.
};

/// A results set: the whole plan's ids (to detect gaps), the shard that produced it and
/// its rows in plan order.
struct ResultsSet {
  std::vector<std::string> plan;
  int shard_index = 0;
  int shard_count = 1;
  std::vector<ResultRow> rows;
};

/// The row of spec from the run's summary.json document.
ResultRow row_from_summary(const RunSpec& spec, const nlohmann::json& summary);

/// Aggregates rows by (file, point), in order of first appearance.
std::vector<PointAggregate> aggregate_points(const std::vector<ResultRow>& rows);

/// results.csv text: id, file, scenario, point, sample, every value key, status, cause,
/// expectations_met, failed_expectations, every metric.
std::string results_csv(const std::vector<ResultRow>& rows);
/// points.csv text: file, scenario, point, sweep values, runs, ok, expectations_met,
/// expectations_pass_rate (expectations_met / runs), mean_ and max_ per metric.
std::string points_csv(const std::vector<PointAggregate>& points);
/// results.json document (rows and points).
nlohmann::json results_json(const ResultsSet& set);

/// Checks a `--metric-figure METRIC:PARAMETER` request against the columns results.csv of
/// plan will have: METRIC a metric, PARAMETER a swept or sampled key (or point, sample).
/// Returns "" when both exist, else the reason listing the names that do.
std::string check_figure_columns(const RunPlan& plan, const std::string& metric,
                                 const std::string& parameter);

/// Reads a results.json document written by results_json. Throws std::runtime_error naming
/// the file when it cannot be read or is not a results document.
ResultsSet read_results_json(const std::filesystem::path& path);

/// Writes results.csv, points.csv and results.json (atomically) into dir under stem
/// ("results" gives results.csv, results.json and points.csv; a shard stem
/// "results.shard-K-of-N" gives those names with points.shard-K-of-N.csv).
void write_results(const std::filesystem::path& dir, const std::string& stem,
                   const ResultsSet& set);

}  // namespace wheeltwin::batch
