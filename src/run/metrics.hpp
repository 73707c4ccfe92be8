// Summary metrics of one run, computed from its recorded rows.
#pragma once

#include <limits>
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

/// Distance of point (x, y) from the reference path of P_r traced by rows[first..last]
/// (a polyline; a single point when the reference stands still) [m].
double distance_to_reference_path(const std::vector<Row>& rows, std::size_t first, std::size_t last,
                                  double x_m, double y_m);

/// Result of one expectation of the scenario, measured from expect.from_s on.
struct Check {
  std::string name;     ///< e.g. "position_error_below_m".
  double bound = 0;     ///< The scenario's bound.
  double measured = 0;  ///< Worst value from from_s on.
  bool pass = false;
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
