#include "wheeltwin/control/trajectory/path_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace wheeltwin::control {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

namespace {

// the largest |w| and |dw/dt| of a plan, sampled every 1 ms
std::pair<double, double> peak_yaw(const PathTrajectory& p) {
  double w = 0.0, wd = 0.0;
  const double T = p.duration_s();
  for (double t = 0.0; t <= T + 1e-3; t += 1e-3) {
    const Reference r = p.at(std::min(t, T));
    w = std::max(w, std::abs(r.eta.y()));
    wd = std::max(wd, std::abs(r.eta_dot.y()));
  }
  return {w, wd};
}

}  // namespace

TrajectoryResult<PathTrajectory> PathTrajectory::plan(BezierPath path, const SpeedLimits& limits) {
  const auto bad = [](double v) { return !std::isfinite(v) || v <= 0.0; };
  if (bad(limits.a_lat_max_mps2))
    return TrajectoryError{-1, "a_lat_max_mps2 = " + num(limits.a_lat_max_mps2) + ": must be > 0"};
  if (bad(limits.cell_m))
    return TrajectoryError{-1, "cell_m = " + num(limits.cell_m) + ": must be > 0"};
  if (!(limits.w_max_radps > 0.0) || !(limits.w_dot_max_radps2 > 0.0))
    return TrajectoryError{-1, "w_max_radps and w_dot_max_radps2 must be > 0"};
  const bool yaw_capped =
      std::isfinite(limits.w_max_radps) || std::isfinite(limits.w_dot_max_radps2);
  if (!yaw_capped) return plan_within(std::move(path), limits, 1.0);

  // yaw caps: the bounds per cell hold between samples to first order only; the plan is
  // checked, and the caps tightened until it holds them
  double margin = 1.0;
  for (int attempt = 0; attempt < 40; ++attempt, margin *= 0.95) {
    auto planned = plan_within(path, limits, margin);
    if (!planned.ok()) return planned;
    const auto [w, wd] = peak_yaw(planned.value());
    if (w <= limits.w_max_radps * (1.0 + 1e-9) && wd <= limits.w_dot_max_radps2 * (1.0 + 1e-9))
      return planned;
  }
  return TrajectoryError{-1, "no plan keeps w_max_radps = " + num(limits.w_max_radps) +
                                 " and w_dot_max_radps2 = " + num(limits.w_dot_max_radps2)};
}

TrajectoryResult<PathTrajectory> PathTrajectory::plan_within(BezierPath path,
                                                             const SpeedLimits& limits,
                                                             double yaw_margin) {
  // curvature cap per cell: the smallest sqrt(a_lat / |kappa|) over the cell and a margin
  const double L = path.length_m();
  const std::size_t cells = std::max<std::size_t>(1, static_cast<std::size_t>(L / limits.cell_m));
  const double cell = L / static_cast<double>(cells);
  const double ds = std::min(0.0025, cell / 4.0);
  std::vector<double> cap(cells, limits.v_max_mps > 0.0 ? limits.v_max_mps : 0.0);
  const auto samples = static_cast<std::size_t>(std::ceil(L / ds));
  // yaw caps: w = kappa v <= w_max; |dw/dt| <= |kappa_s| v^2 + |kappa| a <= w_dot_max with the
  // acceleration held to half of w_dot_max / max |kappa| and the speed capped for the rest
  const double w_max = limits.w_max_radps * yaw_margin;
  const double wd_max = limits.w_dot_max_radps2 * yaw_margin;
  double a_max = limits.a_long_max_mps2;
  if (std::isfinite(wd_max)) {
    double kappa_peak = 0.0;
    for (std::size_t i = 0; i <= samples; ++i) {
      const PathPoint pt = path.at(std::min(L, static_cast<double>(i) * ds));
      kappa_peak =
          std::max(kappa_peak, std::abs(pt.curvature_1pm) + std::abs(pt.dcurvature_ds_1pm2) * ds);
    }
    if (kappa_peak > 0.0) a_max = std::min(a_max, 0.5 * wd_max / kappa_peak);
  }
  for (std::size_t i = 0; i <= samples; ++i) {
    const double s = std::min(L, static_cast<double>(i) * ds);
    // |kappa| between samples is bounded by the sample plus its slope over one sample step
    const PathPoint pt = path.at(s);
    const double kappa = std::abs(pt.curvature_1pm) + std::abs(pt.dcurvature_ds_1pm2) * ds;
    const double kappa_s = std::abs(pt.dcurvature_ds_1pm2) + std::abs(pt.d2curvature_ds2_1pm3) * ds;
    if (kappa_s > 0.0 && std::isfinite(wd_max)) {
      const double c = std::sqrt(std::max(0.0, wd_max - kappa * a_max) / kappa_s);
      const auto lo = static_cast<std::size_t>(std::max(0.0, (s - ds) / cell));
      const auto hi = std::min(cells - 1, static_cast<std::size_t>((s + ds) / cell));
      for (std::size_t k = lo; k <= hi && k < cells; ++k) cap[k] = std::min(cap[k], c);
    }
    if (kappa <= 0.0) continue;
    const double c = std::min(std::sqrt(limits.a_lat_max_mps2 / kappa), w_max / kappa);
    if (c < 1e-3)
      return TrajectoryError{static_cast<int>(path.segment_at(s)),
                             "curvature " + num(kappa) + " 1/m at s = " + num(s) +
                                 " m caps the speed at " + num(c) +
                                 " m/s (a_lat_max_mps2 = " + num(limits.a_lat_max_mps2) + ")"};
    // the cells this sample touches, with one sample of margin either side
    const auto lo = static_cast<std::size_t>(std::max(0.0, (s - ds) / cell));
    const auto hi = std::min(cells - 1, static_cast<std::size_t>((s + ds) / cell));
    for (std::size_t k = lo; k <= hi && k < cells; ++k) cap[k] = std::min(cap[k], c);
  }

  // speed profile along s
  MotionLimits ml;
  ml.v_max = limits.v_max_mps;
  ml.a_max = a_max;
  ml.j_max = limits.jerk_max_mps3;
  auto prof = SpeedProfile::plan(L, cap, ml, limits.speed_quantum_mps);
  if (!prof.ok()) return prof.error();
  return PathTrajectory(std::move(path), std::move(prof).value(), limits);
}

TrajectoryResult<PathTrajectory> PathTrajectory::straight(const Eigen::Vector3d& start_pose,
                                                          double distance_m,
                                                          const SpeedLimits& limits) {
  if (!std::isfinite(distance_m) || distance_m <= 0.0)
    return TrajectoryError{0, "straight distance = " + num(distance_m) +
                                  " m: must be > 0 (reverse driving is not supported)"};
  // collinear, evenly spaced control points: |Q'| is constant, the curvature zero
  const Eigen::Vector2d p0 = start_pose.head<2>();
  const Eigen::Vector2d t(std::cos(start_pose.z()), std::sin(start_pose.z()));
  auto path = BezierPath::from_control_points(
      {p0, p0 + distance_m / 3.0 * t, p0 + 2.0 * distance_m / 3.0 * t, p0 + distance_m * t},
      Continuity::kG2);
  if (!path.ok()) return path.error();
  return plan(std::move(path).value(), limits);
}

PathTrajectory::State PathTrajectory::state_at(double t_s) const noexcept {
  State st;
  st.profile = profile_.at(t_s);
  st.point = path_.at(st.profile.q);
  return st;
}

Reference PathTrajectory::at(double t_s) const noexcept {
  // speed along the path, then yaw rate and its derivatives by the chain rule in s
  const State st = state_at(t_s);
  const double v = st.profile.v, a = st.profile.a, j = st.profile.jerk;
  const double k = st.point.curvature_1pm, ks = st.point.dcurvature_ds_1pm2,
               kss = st.point.d2curvature_ds2_1pm3;
  Reference r;
  r.pose = {st.point.p_m.x(), st.point.p_m.y(), st.point.heading_rad};
  r.eta = {v, k * v};
  r.eta_dot = {a, ks * v * v + k * a};
  r.eta_ddot = {j, kss * v * v * v + 3.0 * ks * v * a + k * j};
  return r;
}

}  // namespace wheeltwin::control
