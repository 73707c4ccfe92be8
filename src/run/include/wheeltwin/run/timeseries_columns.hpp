// The columns of timeseries.csv and replay.csv: one table of names (spelled in common's
// timeseries_column_names.hpp) and values that the writers use, so a column is added once.
#pragma once

#include <span>
#include <string>

#include "wheeltwin/sim/sample.hpp"

namespace wheeltwin::run {

/// One logged row (a Sample without the replay pointer).
using Row = sim::Sample;

/// One column of timeseries.csv: its name (unit in the suffix) and its value in a row.
struct TimeseriesColumn {
  const char* name;
  double (*value)(const Row& row);
  bool integer = false;  ///< Written as an integer (a status code), not as a lossless double.
};

/// Every column of timeseries.csv, in order.
std::span<const TimeseriesColumn> timeseries_columns() noexcept;

/// The columns that follow when the controller's traction stage ran (Row::traction).
std::span<const TimeseriesColumn> traction_columns() noexcept;

/// The columns that follow when the controller ran the EKF (Row::estimate.present): its
/// estimates beside the truth columns.
std::span<const TimeseriesColumn> estimate_columns() noexcept;

/// Which optional column groups a timeseries.csv carries (fixed by its first row).
struct ColumnGroups {
  bool traction = false;  ///< traction_columns() follow.
  bool estimate = false;  ///< estimate_columns() follow (after the traction columns).
};

/// The groups the first row of a run asks for.
ColumnGroups column_groups(const Row& first) noexcept;

/// Appends the header line of timeseries.csv (names, newline) to out, with the groups asked.
void append_timeseries_header(std::string& out, ColumnGroups groups);

/// Appends the line of row to out (lossless numbers, newline), groups as for the header.
void append_timeseries_row(std::string& out, const Row& row, ColumnGroups groups);

/// Appends the header line of replay.csv (t_s and nq state columns, newline) to out.
void append_replay_header(std::string& out, int nq);

/// Appends the replay line at time t_s with state q (nq values) to out.
void append_replay_row(std::string& out, double t_s, const double* q, int nq);

}  // namespace wheeltwin::run
