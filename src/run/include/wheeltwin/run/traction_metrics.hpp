// Metrics of a run with the controller's traction stage: the governor's delay and active
// time, the path (cross-track) error against the reference's path and the time the wheels
// slip beyond a bound. Written to summary.json's "traction" block.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/run/path_error.hpp"
#include "wheeltwin/run/timeseries_columns.hpp"

namespace wheeltwin::run {

/// The traction stage's metrics of one run.
struct TractionMetrics {
  bool present = false;                  ///< The stage ran (rows carry its fields).
  double max_reference_delay_s = 0.0;    ///< Largest delay of the governed reference [s].
  double final_reference_delay_s = 0.0;  ///< Delay at the end of the run [s].
  double governor_active_s = 0.0;        ///< Time with the path rate below 1 [s].
  /// Largest distance of C from the reference's path (the polyline through the logged C_r
  /// within the cross-track window, kCrossTrackWindow_s back and kCrossTrackAhead_s ahead),
  /// from from_s on [m]: the tracking error that the governor's delay does not count.
  double max_path_error_m = 0.0;
  /// Longest stretch of time one wheel's |slip speed| stays above the slip bound [s].
  double longest_slip_above_s = 0.0;
  /// Total time any wheel's |slip speed| is above the slip bound [s].
  double slip_above_total_s = 0.0;
};

/// The traction metrics of a run fed one row at a time. reserve() at set-up; add() allocates
/// nothing after it.
class TractionAccumulator {
 public:
  /// from_s [s] starts the path error; slip_bound_mps [m/s] is the slip bound.
  explicit TractionAccumulator(double from_s = 0.0, double slip_bound_mps = 0.3);
  /// Room for the path window of a run of rows rows (set-up).
  void reserve(std::size_t rows);
  /// Adds the next row (rows in time order). Allocates nothing within the reservation.
  void add(const Row& row) noexcept;
  /// The metrics of the rows added so far; present is false when they carry no traction
  /// fields.
  TractionMetrics metrics() const;

 private:
  double slip_bound_mps_;
  TractionMetrics m_;
  bool any_ = false;
  Row prev_{};
  Eigen::Vector2d stretch_ = Eigen::Vector2d::Zero();  // current time above the bound per wheel
  PathErrorAccumulator path_;                          // C against the path of C_r
};

/// Computes the metrics of rows kept in memory (the same sums as the accumulator).
TractionMetrics compute_traction_metrics(const std::vector<Row>& rows, double from_s,
                                         double slip_bound_mps = 0.3);

}  // namespace wheeltwin::run
