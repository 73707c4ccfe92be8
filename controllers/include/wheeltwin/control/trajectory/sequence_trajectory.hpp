// A sequence of references (go, stop, turn, go ...), each starting where the previous ended,
// so the pose is continuous across pieces.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "wheeltwin/control/trajectory/bezier_path.hpp"
#include "wheeltwin/control/trajectory/path_trajectory.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/trajectory/speed_profile.hpp"

namespace wheeltwin::control {

/// Pieces appended one after another. Every append builds its piece from the current end
/// pose and returns nullopt, or the error (segment = index the piece would have had, rule
/// prefixed with the piece kind); a failed append leaves the sequence unchanged. After the
/// last piece the reference holds the end pose with zero speeds. The pose is continuous at
/// every boundary; speeds are continuous too unless a constant-speed piece starts or ends.
class SequenceTrajectory final : public ReferenceTrajectory {
 public:
  /// An empty sequence resting at start_pose (x [m], y [m], th [rad]).
  explicit SequenceTrajectory(const Eigen::Vector3d& start_pose) : end_pose_(start_pose) {}

  /// Drive straight ahead distance_m (> 0) from rest to rest.
  std::optional<TrajectoryError> go_straight(double distance_m, const SpeedLimits& limits);
  /// Follow Bezier segments through waypoints from rest to rest; the current end pose is
  /// prepended as the first waypoint, so `waypoints` lists the ones after it.
  std::optional<TrajectoryError> follow(const std::vector<Waypoint>& waypoints,
                                        const SpeedLimits& limits, const PathOptions& options = {});
  /// Turn on the spot by angle_rad (either sign).
  std::optional<TrajectoryError> turn(double angle_rad, const MotionLimits& limits);
  /// Hold the current pose for duration_s (> 0) [s].
  std::optional<TrajectoryError> hold(double duration_s);
  /// Constant v_mps [m/s] and w_radps [rad/s] for duration_s (> 0) [s] (speeds jump at the
  /// boundaries).
  std::optional<TrajectoryError> constant_speed(double v_mps, double w_radps, double duration_s);
  /// Ramp from the previous piece's end speeds to v_mps and w_radps at limits.a_long_max_mps2
  /// and turn_limits.a_max, then hold them for hold_s (>= 0) [s] (a speed step, a brake to
  /// rest, a constant-speed run).
  std::optional<TrajectoryError> speed_step(double v_mps, double w_radps, double hold_s,
                                            const SpeedLimits& limits,
                                            const MotionLimits& turn_limits);
  /// A linear chirp from f0_hz to f1_hz over duration_s about the previous piece's end
  /// speeds, amplitude_mps on v and amplitude_radps on w, faded in and out
  /// (IntegratedSpeedTrajectory::chirp).
  std::optional<TrajectoryError> chirp(double amplitude_mps, double amplitude_radps, double f0_hz,
                                       double f1_hz, double duration_s);

  /// Reference at t_s [s]. Never allocates.
  Reference at(double t_s) const noexcept override;
  /// Sum of the piece durations [s].
  double duration_s() const noexcept override { return t_end_; }
  /// Pose at the end of the last piece.
  const Eigen::Vector3d& end_pose() const noexcept { return end_pose_; }
  /// Speeds at the end of the last piece (v [m/s], w [rad/s]); zero for an empty sequence.
  const Eigen::Vector2d& end_speeds() const noexcept { return end_eta_; }
  /// Number of pieces and the start time of piece i [s].
  std::size_t piece_count() const noexcept { return pieces_.size(); }
  double piece_start_s(std::size_t i) const noexcept { return pieces_[i].t0_s; }

 private:
  struct Piece {
    std::unique_ptr<ReferenceTrajectory> traj;
    double t0_s = 0.0;
    double duration_s = 0.0;
  };
  std::optional<TrajectoryError> append(std::unique_ptr<ReferenceTrajectory> traj,
                                        double duration_s);

  std::vector<Piece> pieces_;
  Eigen::Vector3d end_pose_;
  Eigen::Vector2d end_eta_ = Eigen::Vector2d::Zero();
  double t_end_ = 0.0;
};

}  // namespace wheeltwin::control
