#include "wheeltwin/control/trajectory/integrated_speed_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace wheeltwin::control {

namespace {

Eigen::Vector3d unicycle(const Eigen::Vector3d& pose, double v, double w) {
  return {v * std::cos(pose.z()), v * std::sin(pose.z()), w};
}

// the speeds of a law at t, as the unicycle's input
Eigen::Vector2d speeds_at(const IntegratedSpeedTrajectory::SpeedLaw& law, double t) {
  const BodySpeeds s = law(t);
  return {s.v_mps, s.w_radps};
}

bool finite_positive(double x) {
  return std::isfinite(x) && x > 0.0;
}

}  // namespace

IntegratedSpeedTrajectory::IntegratedSpeedTrajectory(const Eigen::Vector3d& start_pose,
                                                     double duration_s, SpeedLaw law)
    : law_(std::move(law)), duration_s_(duration_s) {
  // RK4 over the table's steps
  const auto n = static_cast<std::size_t>(std::ceil(duration_s_ / table_dt_s_));
  poses_.reserve(n + 1);
  poses_.push_back(start_pose);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * table_dt_s_, h = table_dt_s_;
    const Eigen::Vector3d& p = poses_.back();
    const Eigen::Vector2d s0 = speeds_at(law_, t), sm = speeds_at(law_, t + h / 2),
                          s1 = speeds_at(law_, t + h);
    const Eigen::Vector3d k1 = unicycle(p, s0.x(), s0.y());
    const Eigen::Vector3d k2 = unicycle(p + h / 2 * k1, sm.x(), sm.y());
    const Eigen::Vector3d k3 = unicycle(p + h / 2 * k2, sm.x(), sm.y());
    const Eigen::Vector3d k4 = unicycle(p + h * k3, s1.x(), s1.y());
    poses_.push_back(p + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
  }
}

Reference IntegratedSpeedTrajectory::at(double t_s) const noexcept {
  const double t = std::clamp(t_s, 0.0, duration_s_);
  const double u = t / table_dt_s_;
  const std::size_t i = std::min(static_cast<std::size_t>(u), poses_.size() - 1);
  const std::size_t j = std::min(i + 1, poses_.size() - 1);
  const double f = std::clamp(u - static_cast<double>(i), 0.0, 1.0);
  Reference r;
  r.pose = (1.0 - f) * poses_[i] + f * poses_[j];
  const BodySpeeds s = law_(t);
  r.eta = {s.v_mps, s.w_radps};
  r.eta_dot = {s.v_dot_mps2, s.w_dot_radps2};
  return r;
}

TrajectoryResult<IntegratedSpeedTrajectory> IntegratedSpeedTrajectory::speed_step(
    const Eigen::Vector3d& start_pose, double v0_mps, double w0_radps, double v1_mps,
    double w1_radps, double hold_s, double a_mps2, double w_dot_radps2) {
  if (!finite_positive(a_mps2) || !finite_positive(w_dot_radps2))
    return TrajectoryError{-1, "the ramp's acceleration limits must be > 0"};
  if (!std::isfinite(v0_mps) || !std::isfinite(w0_radps) || !std::isfinite(v1_mps) ||
      !std::isfinite(w1_radps) || !std::isfinite(hold_s) || hold_s < 0.0)
    return TrajectoryError{-1, "speeds must be finite and duration_s >= 0"};
  const double tv = std::abs(v1_mps - v0_mps) / a_mps2;
  const double tw = std::abs(w1_radps - w0_radps) / w_dot_radps2;
  const double total = std::max(tv, tw) + hold_s;
  if (total <= 0.0)
    return TrajectoryError{-1, "a speed step to the current speeds needs duration_s > 0"};
  // each speed ramps at its limit, then holds
  const double av = std::copysign(a_mps2, v1_mps - v0_mps);
  const double aw = std::copysign(w_dot_radps2, w1_radps - w0_radps);
  auto law = [=](double t) {
    BodySpeeds s;
    s.v_mps = t < tv ? v0_mps + av * t : v1_mps;
    s.v_dot_mps2 = t < tv ? av : 0.0;
    s.w_radps = t < tw ? w0_radps + aw * t : w1_radps;
    s.w_dot_radps2 = t < tw ? aw : 0.0;
    return s;
  };
  return IntegratedSpeedTrajectory(start_pose, total, law);
}

TrajectoryResult<IntegratedSpeedTrajectory> IntegratedSpeedTrajectory::chirp(
    const Eigen::Vector3d& start_pose, double v0_mps, double w0_radps, double amplitude_mps,
    double amplitude_radps, double f0_hz, double f1_hz, double duration_s) {
  if (!finite_positive(f0_hz) || !finite_positive(f1_hz) || !finite_positive(duration_s))
    return TrajectoryError{-1, "f0_hz, f1_hz and duration_s must be > 0"};
  if (!std::isfinite(amplitude_mps) || !std::isfinite(amplitude_radps) || !std::isfinite(v0_mps) ||
      !std::isfinite(w0_radps))
    return TrajectoryError{-1, "speeds and amplitudes must be finite"};
  const double T = duration_s, fade = std::min(1.0, T / 4.0);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  auto law = [=](double t) {
    // linear fade at both ends
    double e = 1.0, de = 0.0;
    if (t < fade) {
      e = t / fade;
      de = 1.0 / fade;
    } else if (t > T - fade) {
      e = (T - t) / fade;
      de = -1.0 / fade;
    }
    const double phi = kTwoPi * (f0_hz * t + (f1_hz - f0_hz) * t * t / (2.0 * T));
    const double dphi = kTwoPi * (f0_hz + (f1_hz - f0_hz) * t / T);
    const double g = e * std::sin(phi), dg = de * std::sin(phi) + e * std::cos(phi) * dphi;
    BodySpeeds s;
    s.v_mps = v0_mps + amplitude_mps * g;
    s.w_radps = w0_radps + amplitude_radps * g;
    s.v_dot_mps2 = amplitude_mps * dg;
    s.w_dot_radps2 = amplitude_radps * dg;
    return s;
  };
  return IntegratedSpeedTrajectory(start_pose, T, law);
}

}  // namespace wheeltwin::control
