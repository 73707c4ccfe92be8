// References given by their body speeds as functions of time (speed ramps, chirps): the
// pose is integrated once at set-up into a table, so evaluation never allocates.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/trajectory/trajectory_error.hpp"

namespace wheeltwin::control {

/// Body speeds and their first derivatives at one instant.
struct BodySpeeds {
  double v_mps = 0.0;         ///< Forward speed [m/s].
  double w_radps = 0.0;       ///< Yaw rate [rad/s].
  double v_dot_mps2 = 0.0;    ///< Forward acceleration [m/s^2].
  double w_dot_radps2 = 0.0;  ///< Yaw acceleration [rad/s^2].
};

/// A speed law v(t), w(t) over [0, duration_s], integrated from start_pose (RK4 on a 1 ms
/// table, pose interpolated linearly between samples; the interpolation error is below
/// v w dt^2 / 8, under 1e-7 m at chair speeds).
class IntegratedSpeedTrajectory final : public ReferenceTrajectory {
 public:
  using SpeedLaw = std::function<BodySpeeds(double t_s)>;

  /// start_pose: x [m], y [m], th [rad]; law must be finite over [0, duration_s].
  IntegratedSpeedTrajectory(const Eigen::Vector3d& start_pose, double duration_s, SpeedLaw law);

  /// The reference at t_s [s], clamped to [0, duration]. Never allocates.
  Reference at(double t_s) const noexcept override;
  double duration_s() const noexcept override { return duration_s_; }

  /// Ramp from (v0, w0) to (v1, w1) at a_mps2 and w_dot_radps2 (both > 0), then hold (v1, w1)
  /// for hold_s (>= 0) [s].
  static TrajectoryResult<IntegratedSpeedTrajectory> speed_step(const Eigen::Vector3d& start_pose,
                                                                double v0_mps, double w0_radps,
                                                                double v1_mps, double w1_radps,
                                                                double hold_s, double a_mps2,
                                                                double w_dot_radps2);

  /// A linear chirp about the constant speeds (v0, w0): v = v0 + Av e(t) sin(phi(t)),
  /// w = w0 + Aw e(t) sin(phi(t)), phi = 2 pi (f0 t + (f1 - f0) t^2 / (2 T)), with a linear
  /// fade-in and fade-out envelope e over min(1 s, T / 4), so the speeds are continuous at
  /// both ends. f0 > 0, f1 > 0 [Hz], T > 0 [s].
  static TrajectoryResult<IntegratedSpeedTrajectory> chirp(const Eigen::Vector3d& start_pose,
                                                           double v0_mps, double w0_radps,
                                                           double amplitude_mps,
                                                           double amplitude_radps, double f0_hz,
                                                           double f1_hz, double duration_s);

 private:
  SpeedLaw law_;
  double duration_s_ = 0.0;
  double table_dt_s_ = 1e-3;
  std::vector<Eigen::Vector3d> poses_;
};

}  // namespace wheeltwin::control
