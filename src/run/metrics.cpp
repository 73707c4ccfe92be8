#include "run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wheeltwin::run {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// slip ratio of one wheel: slip speed over the larger of wheel and patch speed (floored)
double slip_ratio(double slip_mps, double wheel_speed_radps, double r_m) {
  const double rim_mps = r_m * wheel_speed_radps;
  const double patch_mps = rim_mps - slip_mps;
  return slip_mps / std::max({std::abs(rim_mps), std::abs(patch_mps), 0.1});
}

// slip, chattering, comfort, stopping and saturation metrics over the log
void add_limit_metrics(const std::vector<Row>& rows, const MetricLimits& lim, Metrics& m) {
  const bool slip = lim.wheel_radius_m > 0;
  const bool sat = lim.torque_limit_Nm > 0;
  m.peak_slip_ratio_r = m.peak_slip_ratio_l = slip ? 0.0 : kNaN;
  m.slip_time_above_r_s = m.slip_time_above_l_s = slip ? 0.0 : kNaN;
  m.torque_saturation_time_s = sat ? 0.0 : kNaN;
  int last_sign[2] = {0, 0};
  long sign_changes = 0;
  double a_prev[2] = {0.0, 0.0};
  // last row at which the reference still moved (the stop is the row after it)
  long last_moving = -1;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (std::abs(r.ref.eta.x()) > 1e-6 || std::abs(r.ref.eta.y()) > 1e-6)
      last_moving = static_cast<long>(i);
    for (int w = 0; w < 2; ++w) {
      const double tau = r.torque_Nm[w];
      const int sign = tau > lim.torque_deadband_Nm ? 1 : tau < -lim.torque_deadband_Nm ? -1 : 0;
      if (sign != 0) {
        if (last_sign[w] != 0 && sign != last_sign[w]) ++sign_changes;
        last_sign[w] = sign;
      }
    }
    if (i + 1 >= rows.size()) break;
    // interval quantities: rectangle rule over the log interval
    const Row& n = rows[i + 1];
    const double dt = n.t_s - r.t_s;
    if (dt <= 0) continue;
    if (slip) {
      const double k_r =
          std::abs(slip_ratio(r.slip_mps.x(), r.wheel_speed_radps.x(), lim.wheel_radius_m));
      const double k_l =
          std::abs(slip_ratio(r.slip_mps.y(), r.wheel_speed_radps.y(), lim.wheel_radius_m));
      m.peak_slip_ratio_r = std::max(m.peak_slip_ratio_r, k_r);
      m.peak_slip_ratio_l = std::max(m.peak_slip_ratio_l, k_l);
      if (k_r > lim.slip_ratio_threshold) m.slip_time_above_r_s += dt;
      if (k_l > lim.slip_ratio_threshold) m.slip_time_above_l_s += dt;
    }
    if (sat && r.torque_Nm.cwiseAbs().maxCoeff() >= 0.999 * lim.torque_limit_Nm)
      m.torque_saturation_time_s += dt;
    // comfort: finite differences of the chassis speeds
    const double a[2] = {(n.eta.x() - r.eta.x()) / dt, n.eta.x() * n.eta.y()};
    m.peak_longitudinal_accel_mps2 = std::max(m.peak_longitudinal_accel_mps2, std::abs(a[0]));
    m.peak_lateral_accel_mps2 = std::max(m.peak_lateral_accel_mps2, std::abs(a[1]));
    if (i > 0) {
      m.peak_jerk_mps3 =
          std::max(m.peak_jerk_mps3, std::hypot(a[0] - a_prev[0], a[1] - a_prev[1]) / dt);
    }
    a_prev[0] = a[0];
    a_prev[1] = a[1];
  }
  const double duration_s = rows.back().t_s - rows.front().t_s;
  m.torque_sign_changes_per_s = duration_s > 0 ? static_cast<double>(sign_changes) / duration_s : 0;
  // stopping distance: path of C from the reference's stop (or the given time) to the end
  const long n_rows = static_cast<long>(rows.size());
  // first row of the stop: after the reference's last moving row, or the first at stop_from_s
  long first = last_moving < 0 ? n_rows : last_moving + 1;
  if (!std::isnan(lim.stop_from_s)) {
    first = n_rows;
    for (long i = 0; i < n_rows && first == n_rows; ++i) {
      if (rows[static_cast<std::size_t>(i)].t_s >= lim.stop_from_s - 1e-9) first = i;
    }
  }
  if (first >= n_rows) {
    m.stopping_distance_m = kNaN;
  } else {
    m.stopping_distance_m = 0;
    for (long i = first; i + 1 < n_rows; ++i) {
      const auto& a = rows[static_cast<std::size_t>(i)].pose_C;
      const auto& b = rows[static_cast<std::size_t>(i + 1)].pose_C;
      m.stopping_distance_m += std::hypot(b.x() - a.x(), b.y() - a.y());
    }
  }
}

// distance of (x, y) from the segment a-b
double segment_distance(double ax, double ay, double bx, double by, double x, double y) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  const double u = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(ax + u * dx - x, ay + u * dy - y);
}

// slip above the threshold, wheel loads, late position error and cross-track error
void add_traction_metrics(const std::vector<Row>& rows, const MetricLimits& lim, Metrics& m) {
  double slip_s[2] = {0.0, 0.0};
  m.min_wheel_load_N = std::numeric_limits<double>::infinity();
  m.peak_anti_tip_load_N = m.cross_track_max_m = 0.0;
  m.max_position_error_from_3s_m = rows.back().t_s + 1e-12 >= lim.error_from_s ? 0.0 : kNaN;
  double sum_ct2 = 0.0;
  std::size_t first = 0, last = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    m.min_wheel_load_N = std::min(m.min_wheel_load_N, r.loads.wheel_N.minCoeff());
    m.peak_anti_tip_load_N = std::max(m.peak_anti_tip_load_N, r.loads.anti_tip_N.maxCoeff());
    if (r.t_s + 1e-12 >= lim.error_from_s)
      m.max_position_error_from_3s_m = std::max(m.max_position_error_from_3s_m, r.pos_err_m);
    if (i + 1 < rows.size()) {
      const double dt = rows[i + 1].t_s - r.t_s;
      for (int w = 0; w < 2; ++w) {
        if (std::abs(r.slip_mps[w]) > lim.slip_speed_threshold_mps) slip_s[w] += dt;
      }
    }
    // the window of the reference path around this instant
    while (rows[first].t_s < r.t_s - kCrossTrackWindow_s) ++first;
    while (last + 1 < rows.size() && rows[last + 1].t_s <= r.t_s + kCrossTrackAhead_s) ++last;
    const double ct = distance_to_reference_path(rows, first, last, r.pose_P.x(), r.pose_P.y());
    m.cross_track_max_m = std::max(m.cross_track_max_m, ct);
    sum_ct2 += ct * ct;
  }
  m.slip_over_0p3_s = std::max(slip_s[0], slip_s[1]);
  m.cross_track_rms_m = std::sqrt(sum_ct2 / static_cast<double>(rows.size()));
}

}  // namespace

double distance_to_reference_path(const std::vector<Row>& rows, std::size_t first, std::size_t last,
                                  double x_m, double y_m) {
  const auto& p0 = rows[first].ref.pose;
  double best = std::hypot(p0.x() - x_m, p0.y() - y_m);
  for (std::size_t k = first; k < last; ++k) {
    const auto& a = rows[k].ref.pose;
    const auto& b = rows[k + 1].ref.pose;
    best = std::min(best, segment_distance(a.x(), a.y(), b.x(), b.y(), x_m, y_m));
  }
  return best;
}

Metrics compute_metrics(const std::vector<Row>& rows, const MetricLimits& limits) {
  Metrics m = compute_metrics(rows);
  if (!rows.empty()) {
    add_limit_metrics(rows, limits, m);
    add_traction_metrics(rows, limits, m);
  }
  return m;
}

Metrics compute_metrics(const std::vector<Row>& rows) {
  Metrics m;
  m.peak_slip_ratio_r = m.peak_slip_ratio_l = kNaN;
  m.slip_time_above_r_s = m.slip_time_above_l_s = kNaN;
  m.torque_saturation_time_s = kNaN;
  m.stopping_distance_m = kNaN;
  m.slip_over_0p3_s = m.min_wheel_load_N = m.peak_anti_tip_load_N = kNaN;
  m.max_position_error_from_3s_m = m.cross_track_max_m = m.cross_track_rms_m = kNaN;
  if (rows.empty()) return m;
  double sum_pos2 = 0, sum_th2 = 0;
  long last_outside = -1;  // last row with |C - C_r| >= 0.1 m
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    sum_pos2 += r.pos_err_m * r.pos_err_m;
    sum_th2 += r.error.z() * r.error.z();
    m.max_position_error_m = std::max(m.max_position_error_m, r.pos_err_m);
    m.max_heading_error_rad = std::max(m.max_heading_error_rad, std::abs(r.error.z()));
    m.peak_torque_Nm = std::max(m.peak_torque_Nm, r.torque_Nm.cwiseAbs().maxCoeff());
    if (r.pos_err_m >= 0.1) last_outside = static_cast<long>(i);
    // mechanical power at the wheels, rectangle rule over the log interval
    if (i + 1 < rows.size()) {
      const double dt = rows[i + 1].t_s - r.t_s;
      m.control_energy_J += dt * (std::abs(r.torque_Nm.x() * r.wheel_speed_radps.x()) +
                                  std::abs(r.torque_Nm.y() * r.wheel_speed_radps.y()));
    }
  }
  const double n = static_cast<double>(rows.size());
  m.rms_position_error_m = std::sqrt(sum_pos2 / n);
  m.rms_heading_error_rad = std::sqrt(sum_th2 / n);
  m.final_position_error_m = rows.back().pos_err_m;
  const long n_rows = static_cast<long>(rows.size());
  m.settle_time_0p1m_s = last_outside < 0 ? rows.front().t_s
                         : last_outside + 1 < n_rows
                             ? rows[static_cast<std::size_t>(last_outside + 1)].t_s
                             : std::numeric_limits<double>::quiet_NaN();
  m.sim_time_s = rows.back().t_s;
  return m;
}

std::vector<Check> evaluate_expectations(const scenario::ExpectSpec& expect,
                                         const std::vector<Row>& rows) {
  std::vector<Check> out;
  auto worst = [&](auto value) {
    double w = 0.0;
    for (const Row& r : rows) {
      if (r.t_s + 1e-12 >= expect.from_s) w = std::max(w, value(r));
    }
    return w;
  };
  auto add = [&](const char* name, const std::optional<double>& bound, auto value) {
    if (!bound) return;
    Check c{name, *bound, worst(value), false};
    c.pass = c.measured < c.bound;
    out.push_back(c);
  };
  add("position_error_below_m", expect.position_error_below_m,
      [](const Row& r) { return r.pos_err_m; });
  add("heading_error_below_rad", expect.heading_error_below_rad,
      [](const Row& r) { return std::abs(r.error.z()); });
  add("speed_error_below_mps", expect.speed_error_below_mps,
      [](const Row& r) { return std::abs(r.eta.x() - r.ref.eta.x()); });
  return out;
}

std::string failed_check_names(const std::vector<Check>& checks) {
  std::string out;
  for (const Check& c : checks) {
    if (!c.pass) out += (out.empty() ? "" : ", ") + c.name;
  }
  return out;
}

}  // namespace wheeltwin::run
