#include "wheeltwin/control/trajectory/plan_summary.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::control {

TrajectoryResult<PlanSummary> summarise_plan(const ReferenceTrajectory& traj, double dt_s,
                                             std::vector<PlanRow>* rows, double horizon_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return TrajectoryError{-1, "dt_s must be > 0"};
  const double T = horizon_s > 0.0 ? horizon_s : traj.duration_s();
  if (!std::isfinite(T) || T <= 0.0)
    return TrajectoryError{-1,
                           "horizon must be finite and > 0 (give horizon_s for an endless "
                           "reference)"};
  if (rows) rows->clear();

  // samples on the grid and at the end, distance by the trapezoid rule
  PlanSummary sum;
  const auto n = static_cast<std::size_t>(std::ceil(T / dt_s - 1e-9));
  double s = 0.0, v_prev = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = std::min(T, static_cast<double>(i) * dt_s);
    const Reference r = traj.at(t);
    const double v = r.eta.x(), w = r.eta.y();
    if (i > 0)
      s += 0.5 * (std::abs(v_prev) + std::abs(v)) *
           (t - std::min(T, static_cast<double>(i - 1) * dt_s));
    v_prev = v;
    PlanRow row;
    row.t_s = t;
    row.s_m = s;
    row.x_m = r.pose.x();
    row.y_m = r.pose.y();
    row.heading_rad = r.pose.z();
    row.v_mps = v;
    row.w_radps = w;
    row.curvature_1pm = std::abs(v) > 1e-9 ? w / v : 0.0;
    row.a_long_mps2 = r.eta_dot.x();
    row.a_lat_mps2 = v * w;
    row.jerk_mps3 = r.eta_ddot.x();
    sum.peak_speed_mps = std::max(sum.peak_speed_mps, std::abs(v));
    sum.peak_yaw_rate_radps = std::max(sum.peak_yaw_rate_radps, std::abs(w));
    sum.peak_a_long_mps2 = std::max(sum.peak_a_long_mps2, std::abs(row.a_long_mps2));
    sum.peak_a_lat_mps2 = std::max(sum.peak_a_lat_mps2, std::abs(row.a_lat_mps2));
    sum.peak_jerk_mps3 = std::max(sum.peak_jerk_mps3, std::abs(row.jerk_mps3));
    ++sum.row_count;
    if (rows) rows->push_back(row);
  }
  sum.length_m = s;
  sum.duration_s = T;
  return sum;
}

}  // namespace wheeltwin::control
