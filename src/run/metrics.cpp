#include "wheeltwin/run/metrics.hpp"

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

bool reference_moves(const Row& r) {
  return std::abs(r.ref.eta.x()) > 1e-6 || std::abs(r.ref.eta.y()) > 1e-6;
}

}  // namespace

void MetricsAccumulator::add(const Row& n) noexcept {
  if (rows_ == 0) first_ = n;
  // tracking: squares, maxima, the last row outside 0.1 m
  sum_pos2_ += n.pos_err_m * n.pos_err_m;
  sum_th2_ += n.error.z() * n.error.z();
  m_.max_position_error_m = std::max(m_.max_position_error_m, n.pos_err_m);
  m_.max_heading_error_rad = std::max(m_.max_heading_error_rad, std::abs(n.error.z()));
  m_.peak_torque_Nm = std::max(m_.peak_torque_Nm, n.torque_Nm.cwiseAbs().maxCoeff());
  if (outside_) settle_s_ = n.t_s;
  outside_ = n.pos_err_m >= 0.1;
  ever_outside_ = ever_outside_ || outside_;
  if (rows_ > 0) add_interval(prev_, n);
  if (has_limits_) add_limit_row(n);
  // stability: loads of the contact solve, the late position error, the cross-track error
  if (has_limits_) {
    min_wheel_load_N_ = std::min(min_wheel_load_N_, n.loads.wheel_N.minCoeff());
    peak_anti_tip_load_N_ = std::max(peak_anti_tip_load_N_, n.loads.anti_tip_N.maxCoeff());
    if (n.t_s + 1e-12 >= limits_.error_from_s)
      max_error_from_m_ = std::max(max_error_from_m_, n.pos_err_m);
    cross_track_.add(n.t_s, n.ref.pose.head<2>(), n.pose_P.head<2>());
  }
  prev_ = n;
  ++rows_;
}

// quantities of the log interval from r to n (rectangle rule), r the row rows_ - 1
void MetricsAccumulator::add_interval(const Row& r, const Row& n) noexcept {
  // mechanical power at the wheels
  const double dt = n.t_s - r.t_s;
  m_.control_energy_J += dt * (std::abs(r.torque_Nm.x() * r.wheel_speed_radps.x()) +
                               std::abs(r.torque_Nm.y() * r.wheel_speed_radps.y()));
  // stopping distance: the path of C from the first row of the stop on
  if (has_limits_ && stopping_) {
    m_.stopping_distance_m += std::hypot(n.pose_C.x() - r.pose_C.x(), n.pose_C.y() - r.pose_C.y());
  }
  if (!has_limits_ || dt <= 0) return;
  const MetricLimits& lim = limits_;
  for (int w = 0; w < 2; ++w) {
    if (std::abs(r.slip_mps[w]) > lim.slip_speed_threshold_mps) slip_over_s_[w] += dt;
  }
  if (lim.wheel_radius_m > 0) {
    const double k_r =
        std::abs(slip_ratio(r.slip_mps.x(), r.wheel_speed_radps.x(), lim.wheel_radius_m));
    const double k_l =
        std::abs(slip_ratio(r.slip_mps.y(), r.wheel_speed_radps.y(), lim.wheel_radius_m));
    m_.peak_slip_ratio_r = std::max(m_.peak_slip_ratio_r, k_r);
    m_.peak_slip_ratio_l = std::max(m_.peak_slip_ratio_l, k_l);
    if (k_r > lim.slip_ratio_threshold) m_.slip_time_above_r_s += dt;
    if (k_l > lim.slip_ratio_threshold) m_.slip_time_above_l_s += dt;
  }
  if (lim.torque_limit_Nm > 0 && r.torque_Nm.cwiseAbs().maxCoeff() >= 0.999 * lim.torque_limit_Nm)
    m_.torque_saturation_time_s += dt;
  // comfort: finite differences of the chassis speeds
  const double a[2] = {(n.eta.x() - r.eta.x()) / dt, n.eta.x() * n.eta.y()};
  m_.peak_longitudinal_accel_mps2 = std::max(m_.peak_longitudinal_accel_mps2, std::abs(a[0]));
  m_.peak_lateral_accel_mps2 = std::max(m_.peak_lateral_accel_mps2, std::abs(a[1]));
  if (rows_ > 1) {
    m_.peak_jerk_mps3 =
        std::max(m_.peak_jerk_mps3, std::hypot(a[0] - a_prev_[0], a[1] - a_prev_[1]) / dt);
  }
  a_prev_[0] = a[0];
  a_prev_[1] = a[1];
}

// chattering of one row and where the stop begins
void MetricsAccumulator::add_limit_row(const Row& row) noexcept {
  for (int w = 0; w < 2; ++w) {
    const double tau = row.torque_Nm[w];
    const double band = limits_.torque_deadband_Nm;
    const int sign = tau > band ? 1 : tau < -band ? -1 : 0;
    if (sign != 0) {
      if (last_sign_[w] != 0 && sign != last_sign_[w]) ++sign_changes_;
      last_sign_[w] = sign;
    }
  }
  // the stop: the first row after the reference's last moving one, or the first row at the
  // given time (a fault's onset)
  const bool moving = reference_moves(row);
  if (std::isnan(limits_.stop_from_s)) {
    if (moving) {
      stopping_ = false;
    } else if (prev_moving_) {
      stopping_ = true;
      m_.stopping_distance_m = 0;
    }
  } else if (!stopping_ && row.t_s >= limits_.stop_from_s - 1e-9) {
    stopping_ = true;
    m_.stopping_distance_m = 0;
  }
  prev_moving_ = moving;
}

Metrics MetricsAccumulator::metrics() const noexcept {
  Metrics m = m_;
  if (!has_limits_ || rows_ == 0) {
    m.peak_slip_ratio_r = m.peak_slip_ratio_l = kNaN;
    m.slip_time_above_r_s = m.slip_time_above_l_s = kNaN;
    m.torque_saturation_time_s = kNaN;
    m.stopping_distance_m = kNaN;
    m.slip_over_0p3_s = m.min_wheel_load_N = m.peak_anti_tip_load_N = kNaN;
    m.max_position_error_from_3s_m = m.cross_track_max_m = m.cross_track_rms_m = kNaN;
  } else {
    m.slip_over_0p3_s = std::max(slip_over_s_[0], slip_over_s_[1]);
    m.min_wheel_load_N = min_wheel_load_N_;
    m.peak_anti_tip_load_N = peak_anti_tip_load_N_;
    m.max_position_error_from_3s_m =
        prev_.t_s + 1e-12 >= limits_.error_from_s ? max_error_from_m_ : kNaN;
    m.cross_track_max_m = cross_track_.max_m();
    m.cross_track_rms_m = cross_track_.rms_m();
    if (!(limits_.wheel_radius_m > 0)) {
      m.peak_slip_ratio_r = m.peak_slip_ratio_l = kNaN;
      m.slip_time_above_r_s = m.slip_time_above_l_s = kNaN;
    }
    if (!(limits_.torque_limit_Nm > 0)) m.torque_saturation_time_s = kNaN;
    if (!stopping_) m.stopping_distance_m = kNaN;
    const double duration_s = prev_.t_s - first_.t_s;
    m.torque_sign_changes_per_s =
        duration_s > 0 ? static_cast<double>(sign_changes_) / duration_s : 0;
  }
  if (rows_ == 0) return m;
  const double n = static_cast<double>(rows_);
  m.rms_position_error_m = std::sqrt(sum_pos2_ / n);
  m.rms_heading_error_rad = std::sqrt(sum_th2_ / n);
  m.final_position_error_m = prev_.pos_err_m;
  m.settle_time_0p1m_s = !ever_outside_ ? first_.t_s
                         : !outside_    ? settle_s_
                                        : std::numeric_limits<double>::quiet_NaN();
  m.sim_time_s = prev_.t_s;
  return m;
}

void ExpectationAccumulator::add(const Row& r) noexcept {
  if (!(r.t_s + 1e-12 >= expect_.from_s)) return;
  worst_[0] = std::max(worst_[0], r.pos_err_m);
  worst_[1] = std::max(worst_[1], std::abs(r.error.z()));
  worst_[2] = std::max(worst_[2], std::abs(r.eta.x() - r.ref.eta.x()));
}

std::vector<Check> ExpectationAccumulator::checks() const {
  std::vector<Check> out;
  const std::pair<const char*, const std::optional<double>*> bounds[] = {
      {"position_error_below_m", &expect_.position_error_below_m},
      {"heading_error_below_rad", &expect_.heading_error_below_rad},
      {"speed_error_below_mps", &expect_.speed_error_below_mps}};
  for (std::size_t i = 0; i < std::size(bounds); ++i) {
    const auto& [name, bound] = bounds[i];
    if (!bound->has_value()) continue;
    Check c{name, **bound, worst_[i], false};
    c.pass = c.measured < c.bound;
    out.push_back(c);
  }
  return out;
}

void MetricsAccumulator::reserve(std::size_t rows) {
  cross_track_ = PathErrorAccumulator(kCrossTrackWindow_s, kCrossTrackAhead_s);
  cross_track_.reserve(std::min(rows, kCrossTrackRows));
}

Metrics compute_metrics(const std::vector<Row>& rows, const MetricLimits& limits) {
  MetricsAccumulator acc(limits);
  acc.reserve(rows.size());
  for (const Row& r : rows) acc.add(r);
  return acc.metrics();
}

Metrics compute_metrics(const std::vector<Row>& rows) {
  MetricsAccumulator acc;
  for (const Row& r : rows) acc.add(r);
  return acc.metrics();
}

std::vector<Check> evaluate_expectations(const scenario::ExpectSpec& expect,
                                         const std::vector<Row>& rows) {
  ExpectationAccumulator acc(expect);
  for (const Row& r : rows) acc.add(r);
  return acc.checks();
}

std::string failed_check_names(const std::vector<Check>& checks) {
  std::string out;
  for (const Check& c : checks) {
    if (!c.pass) out += (out.empty() ? "" : ", ") + c.name;
  }
  return out;
}

}  // namespace wheeltwin::run
