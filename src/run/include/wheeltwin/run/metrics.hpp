// Summary metrics and expectation checks of one run, accumulated row by row in bounded
// memory (the run streams its log to disk), or computed from rows kept in memory.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "wheeltwin/run/path_error.hpp"
#include "wheeltwin/run/timeseries_columns.hpp"
#include "wheeltwin/scenario/scenario.hpp"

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
  // slip, chattering, comfort and constraints (NaN where the limits needed are not given)
  /// Peak |slip ratio| per wheel (right, left): (r w - v_patch) / max(|r w|, |v_patch|, 0.1 m/s).
  double peak_slip_ratio_r = 0, peak_slip_ratio_l = 0;
  /// Time with |slip ratio| above MetricLimits::slip_ratio_threshold per wheel [s].
  double slip_time_above_r_s = 0, slip_time_above_l_s = 0;
  /// Sign changes of the wheel torques (both wheels, ignoring |tau| below the deadband) per
  /// second of simulated time, at the log rate [1/s].
  double torque_sign_changes_per_s = 0;
  double peak_longitudinal_accel_mps2 = 0;  ///< max |dv/dt| of the chassis [m/s^2].
  double peak_lateral_accel_mps2 = 0;       ///< max |v w| of the chassis [m/s^2].
  double peak_jerk_mps3 = 0;                ///< max |d(a_long, a_lat)/dt| [m/s^3].
  /// Distance the centre of mass travels after the reference comes to rest for good (NaN
  /// when the reference never stops after moving), or, when MetricLimits::stop_from_s is
  /// given (a fault's onset), after that time [m].
  double stopping_distance_m = 0;
  /// Time any wheel torque sits at the torque limit (within 0.1 %) [s].
  double torque_saturation_time_s = 0;
  // traction and stability (the envelope Monte Carlo's classification)
  /// Total time a drive wheel's |slip speed| exceeds MetricLimits::slip_speed_threshold_mps,
  /// the larger of the two wheels [s].
  double slip_over_0p3_s = 0;
  /// Lowest normal load of the drive wheels and casters from the contact solve [N].
  double min_wheel_load_N = 0;
  /// Largest normal load on an anti-tip roller [N].
  double peak_anti_tip_load_N = 0;
  /// Largest |C - C_r| from MetricLimits::error_from_s on [m].
  double max_position_error_from_3s_m = 0;
  /// Largest and RMS distance of P from the reference's path of P_r (the nearest point of
  /// the path the reference traced within kCrossTrackWindow_s of the instant) [m].
  double cross_track_max_m = 0, cross_track_rms_m = 0;
};

/// The reference path searched for the cross-track error: this far back in time from each
/// instant (a chair that falls behind its clock by up to this is still measured against
/// the path, not the clock) and kCrossTrackAhead_s ahead [s].
inline constexpr double kCrossTrackWindow_s = 30.0;
inline constexpr double kCrossTrackAhead_s = 2.0;

/// What the slip, chattering and constraint metrics need beyond the rows.
struct MetricLimits {
  double wheel_radius_m = 0;          ///< Drive wheel radius r [m]; <= 0: no slip ratio.
  double torque_limit_Nm = 0;         ///< Per-wheel torque limit [N m]; <= 0: no saturation.
  double slip_ratio_threshold = 0.1;  ///< |slip ratio| above this counts as slipping [-].
  double torque_deadband_Nm = 0.5;    ///< |tau| below this does not count as a sign [N m].
  /// Time the stopping distance counts from (the earliest fault's onset, see
  /// scenario::earliest_fault_onset_s); NaN: from the reference's stop [s].
  double stop_from_s = std::numeric_limits<double>::quiet_NaN();
  /// |slip speed| above this counts for slip_over_0p3_s [m/s].
  double slip_speed_threshold_mps = 0.3;
  /// max_position_error_from_3s_m counts from here [s].
  double error_from_s = 3.0;
};

/// The most rows of the cross-track window kept (32 s at a 1 kHz log); a window holding more
/// is cut to the newest.
inline constexpr std::size_t kCrossTrackRows = 40000;

/// Result of one expectation of the scenario, measured from expect.from_s on.
struct Check {
  std::string name;     ///< e.g. "position_error_below_m".
  double bound = 0;     ///< The scenario's bound.
  double measured = 0;  ///< Worst value from from_s on.
  bool pass = false;
};

/// The metrics of a run fed one row at a time, in constant memory: after the same rows,
/// metrics() equals compute_metrics() of them bit for bit (the same sums in the same order).
class MetricsAccumulator {
 public:
  /// Without limits: the slip ratio, saturation and stopping metrics stay NaN.
  MetricsAccumulator() = default;
  explicit MetricsAccumulator(const MetricLimits& limits) : limits_(limits), has_limits_(true) {}
  /// Room for the cross-track window of a run of rows rows (set-up; without it the
  /// cross-track error stays 0).
  void reserve(std::size_t rows);
  /// Adds the next row (rows in time order). Allocates nothing.
  void add(const Row& row) noexcept;
  /// The metrics of the rows added so far.
  Metrics metrics() const noexcept;

 private:
  void add_interval(const Row& r, const Row& n) noexcept;
  void add_limit_row(const Row& row) noexcept;

  MetricLimits limits_;
  bool has_limits_ = false;
  Metrics m_;  // maxima, sums and peaks so far
  std::size_t rows_ = 0;
  Row first_, prev_;
  double sum_pos2_ = 0, sum_th2_ = 0;
  bool outside_ = false, ever_outside_ = false;  // settling: the last row at >= 0.1 m
  double settle_s_ = 0;
  int last_sign_[2] = {0, 0};
  long sign_changes_ = 0;
  double a_prev_[2] = {0.0, 0.0};
  bool prev_moving_ = false;
  bool stopping_ = false;  // the stopping distance counts from a row already added
  double slip_over_s_[2] = {0.0, 0.0};
  double min_wheel_load_N_ = std::numeric_limits<double>::infinity();
  double peak_anti_tip_load_N_ = 0.0, max_error_from_m_ = 0.0;
  PathErrorAccumulator cross_track_;
};

/// The expectation checks of a run fed one row at a time: the worst value of each bounded
/// quantity from expect.from_s on.
class ExpectationAccumulator {
 public:
  ExpectationAccumulator() = default;
  explicit ExpectationAccumulator(const scenario::ExpectSpec& expect) : expect_(expect) {}
  /// Adds the next row. Allocates nothing.
  void add(const Row& row) noexcept;
  /// One check per bound the expect block sets, in the order of the keys.
  std::vector<Check> checks() const;

 private:
  scenario::ExpectSpec expect_;
  double worst_[3] = {0.0, 0.0, 0.0};  // position [m], heading [rad], speed [m/s]
};

/// Computes the metrics of rows (at least one row); the slip ratio and saturation metrics
/// are NaN (no limits given).
Metrics compute_metrics(const std::vector<Row>& rows);

/// Computes every metric of rows with the wheel radius and limits of the run.
Metrics compute_metrics(const std::vector<Row>& rows, const MetricLimits& limits);

/// Names of the checks that failed, in order ("" joined by ", "; empty when all pass).
std::string failed_check_names(const std::vector<Check>& checks);

/// Evaluates the scenario's expect block on rows.
std::vector<Check> evaluate_expectations(const scenario::ExpectSpec& expect,
                                         const std::vector<Row>& rows);

}  // namespace wheeltwin::run
