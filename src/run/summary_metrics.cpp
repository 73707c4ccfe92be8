#include "wheeltwin/run/summary_metrics.hpp"

#include <array>
#include <cmath>
#include <string_view>

namespace wheeltwin::run {
namespace {

// one entry per metric: its key, its unit, the expression that reads it from run r, and its
// flags (integer, every_ok_run, wall_clock)
#define WT_METRIC(key, unit, expr, integer, every_ok_run, wall_clock)                    \
  SummaryMetric {                                                                        \
    key, unit, [](const RunResult& r) -> double { return expr; }, integer, every_ok_run, \
        wall_clock                                                                       \
  }

const auto kMetrics = std::to_array<SummaryMetric>({
    WT_METRIC("rms_position_error_m", "m", r.metrics.rms_position_error_m, false, true, false),
    WT_METRIC("max_position_error_m", "m", r.metrics.max_position_error_m, false, true, false),
    WT_METRIC("final_position_error_m", "m", r.metrics.final_position_error_m, false, true, false),
    WT_METRIC("rms_heading_error_rad", "rad", r.metrics.rms_heading_error_rad, false, true, false),
    WT_METRIC("max_heading_error_rad", "rad", r.metrics.max_heading_error_rad, false, true, false),
    WT_METRIC("control_energy_J", "J", r.metrics.control_energy_J, false, true, false),
    WT_METRIC("peak_torque_Nm", "N m", r.metrics.peak_torque_Nm, false, true, false),
    WT_METRIC("settle_time_0p1m_s", "s", r.metrics.settle_time_0p1m_s, false, false, false),
    WT_METRIC("sim_time_s", "s", r.t_end_s, false, false, false),
    WT_METRIC("wall_time_s", "s", r.wall_time_s, false, false, true),
    WT_METRIC("real_time_factor", "-", r.wall_time_s > 0 ? r.t_end_s / r.wall_time_s : NAN, false,
              false, true),
    WT_METRIC("control_errors", "-", static_cast<double>(r.control_errors), true, false, false),
    WT_METRIC("peak_slip_ratio_r", "-", r.metrics.peak_slip_ratio_r, false, false, false),
    WT_METRIC("peak_slip_ratio_l", "-", r.metrics.peak_slip_ratio_l, false, false, false),
    WT_METRIC("slip_time_above_r_s", "s", r.metrics.slip_time_above_r_s, false, false, false),
    WT_METRIC("slip_time_above_l_s", "s", r.metrics.slip_time_above_l_s, false, false, false),
    WT_METRIC("torque_sign_changes_per_s", "1/s", r.metrics.torque_sign_changes_per_s, false, false,
              false),
    WT_METRIC("peak_longitudinal_accel_mps2", "m/s^2", r.metrics.peak_longitudinal_accel_mps2,
              false, false, false),
    WT_METRIC("peak_lateral_accel_mps2", "m/s^2", r.metrics.peak_lateral_accel_mps2, false, false,
              false),
    WT_METRIC("peak_jerk_mps3", "m/s^3", r.metrics.peak_jerk_mps3, false, false, false),
    WT_METRIC("stopping_distance_m", "m", r.metrics.stopping_distance_m, false, false, false),
    WT_METRIC("torque_saturation_time_s", "s", r.metrics.torque_saturation_time_s, false, false,
              false),
    WT_METRIC("slip_over_0p3_s", "s", r.metrics.slip_over_0p3_s, false, false, false),
    WT_METRIC("min_wheel_load_N", "N", r.metrics.min_wheel_load_N, false, false, false),
    WT_METRIC("peak_anti_tip_load_N", "N", r.metrics.peak_anti_tip_load_N, false, false, false),
    WT_METRIC("max_position_error_from_3s_m", "m", r.metrics.max_position_error_from_3s_m, false,
              false, false),
    WT_METRIC("cross_track_max_m", "m", r.metrics.cross_track_max_m, false, false, false),
    WT_METRIC("cross_track_rms_m", "m", r.metrics.cross_track_rms_m, false, false, false),
    WT_METRIC("reference_friction_use_max", "-", r.reference_limits.friction_use_max, false, false,
              false),
    WT_METRIC("reference_load_fraction_min", "-", r.reference_limits.load_fraction_min, false,
              false, false),
    // 1 feasible, 0 not, null when the model lacks what the check needs
    WT_METRIC("reference_feasible", "-",
              r.reference_limits_known ? (r.reference_limits.feasible ? 1.0 : 0.0) : NAN, true,
              false, false),
});

#undef WT_METRIC

}  // namespace

std::span<const SummaryMetric> summary_metrics() noexcept {
  return kMetrics;
}

const SummaryMetric* find_summary_metric(const char* name) noexcept {
  for (const SummaryMetric& m : kMetrics) {
    if (std::string_view(m.name) == name) return &m;
  }
  return nullptr;
}

}  // namespace wheeltwin::run
