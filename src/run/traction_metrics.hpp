// Metrics of a run with the controller's traction stage: the governor's delay and active
// time, the path (cross-track) error against the reference's path and the time the wheels
// slip beyond a bound. Written to summary.json's "traction" block.
#pragma once

#include <vector>

#include "run/recorder.hpp"

namespace wheeltwin::run {

/// The traction stage's metrics of one run.
struct TractionMetrics {
  bool present = false;                  ///< The stage ran (rows carry its fields).
  double max_reference_delay_s = 0.0;    ///< Largest delay of the governed reference [s].
  double final_reference_delay_s = 0.0;  ///< Delay at the end of the run [s].
  double governor_active_s = 0.0;        ///< Time with the path rate below 1 [s].
  /// Largest distance of C from the reference's path (the polyline through every logged C_r),
  /// from from_s on [m]: the tracking error that the governor's delay does not count.
  double max_path_error_m = 0.0;
  /// Longest stretch of time one wheel's |slip speed| stays above the slip bound [s].
  double longest_slip_above_s = 0.0;
  /// Total time any wheel's |slip speed| is above the slip bound [s].
  double slip_above_total_s = 0.0;
};

/// Computes the metrics of rows; present is false (and the rest zero) when the rows carry no
/// traction-stage fields. from_s [s] starts the path error; slip_bound_mps [m/s] is the slip bound.
TractionMetrics compute_traction_metrics(const std::vector<Row>& rows, double from_s,
                                         double slip_bound_mps = 0.3);

/// Distance [m] of point p from the polyline through path (at least one point).
double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& path);

}  // namespace wheeltwin::run
