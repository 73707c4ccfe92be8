// Summary metrics of one run, computed from its recorded rows.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "run/recorder.hpp"
#include "scenario/scenario.hpp"

namespace wheeltwin::run {

/// The metrics written to summary.json (units in the names).
struct Metrics {
  double rms_position_error_m = 0;
  double max_position_error_m = 0;
  double final_position_error_m = 0;
  double rms_heading_error_rad = 0;
  double max_heading_error_rad = 0;
  /// Time after which |C - C_r| stays below 0.1 m; NaN if it never settles [s].
  double settle_time_0p1m_s = 0;
  double control_energy_J = 0;  ///< integral of |tau_r w_r| + |tau_l w_l| dt [J].
  double peak_torque_Nm = 0;
  double sim_time_s = 0;
};

/// Result of one expectation of the scenario, measured from expect.from_s on.
struct Check {
  std::string name;     ///< e.g. "position_error_below_m".
  double bound = 0;     ///< The scenario's bound.
  double measured = 0;  ///< Worst value from from_s on.
  bool pass = false;
};

/// Computes the metrics of rows (at least one row).
Metrics compute_metrics(const std::vector<Row>& rows);

/// Evaluates the scenario's expect block on rows.
std::vector<Check> evaluate_expectations(const scenario::ExpectSpec& expect,
                                         const std::vector<Row>& rows);

}  // namespace wheeltwin::run
