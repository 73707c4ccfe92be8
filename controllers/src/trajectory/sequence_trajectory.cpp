#include "wheeltwin/control/trajectory/sequence_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "wheeltwin/control/trajectory/integrated_speed_trajectory.hpp"
#include "wheeltwin/control/trajectory/turn_on_spot_trajectory.hpp"

namespace wheeltwin::control {

namespace {

TrajectoryError piece_error(std::size_t index, const char* kind, const TrajectoryError& e) {
  return TrajectoryError{static_cast<int>(index), std::string(kind) + ": " + e.message()};
}

}  // namespace

std::optional<TrajectoryError> SequenceTrajectory::append(std::unique_ptr<ReferenceTrajectory> traj,
                                                          double duration_s) {
  // the next piece starts at this piece's end pose
  const Reference end = traj->at(duration_s);
  pieces_.push_back(Piece{std::move(traj), t_end_, duration_s});
  t_end_ += duration_s;
  end_pose_ = end.pose;
  end_eta_ = end.eta;
  return std::nullopt;
}

std::optional<TrajectoryError> SequenceTrajectory::go_straight(double distance_m,
                                                               const SpeedLimits& limits) {
  auto p = PathTrajectory::straight(end_pose_, distance_m, limits);
  if (!p.ok()) return piece_error(pieces_.size(), "go_straight", p.error());
  const double T = p.value().duration_s();
  return append(std::make_unique<PathTrajectory>(std::move(p).value()), T);
}

std::optional<TrajectoryError> SequenceTrajectory::follow(const std::vector<Waypoint>& waypoints,
                                                          const SpeedLimits& limits,
                                                          const PathOptions& options) {
  std::vector<Waypoint> all;
  all.reserve(waypoints.size() + 1);
  Waypoint first;
  first.x_m = end_pose_.x();
  first.y_m = end_pose_.y();
  first.heading_rad = end_pose_.z();
  all.push_back(first);
  all.insert(all.end(), waypoints.begin(), waypoints.end());
  auto path = BezierPath::from_waypoints(all, options);
  if (!path.ok()) return piece_error(pieces_.size(), "follow", path.error());
  auto p = PathTrajectory::plan(std::move(path).value(), limits);
  if (!p.ok()) return piece_error(pieces_.size(), "follow", p.error());
  const double T = p.value().duration_s();
  return append(std::make_unique<PathTrajectory>(std::move(p).value()), T);
}

std::optional<TrajectoryError> SequenceTrajectory::turn(double angle_rad,
                                                        const MotionLimits& limits) {
  auto p = TurnOnSpotTrajectory::plan(end_pose_, angle_rad, limits);
  if (!p.ok()) return piece_error(pieces_.size(), "turn", p.error());
  const double T = p.value().duration_s();
  return append(std::make_unique<TurnOnSpotTrajectory>(std::move(p).value()), T);
}

std::optional<TrajectoryError> SequenceTrajectory::hold(double duration_s) {
  if (!std::isfinite(duration_s) || duration_s <= 0.0)
    return TrajectoryError{static_cast<int>(pieces_.size()), "hold: duration must be > 0"};
  return append(std::make_unique<HoldPoseTrajectory>(end_pose_), duration_s);
}

std::optional<TrajectoryError> SequenceTrajectory::constant_speed(double v_mps, double w_radps,
                                                                  double duration_s) {
  if (!std::isfinite(duration_s) || duration_s <= 0.0 || !std::isfinite(v_mps) ||
      !std::isfinite(w_radps))
    return TrajectoryError{static_cast<int>(pieces_.size()),
                           "constant_speed: speeds must be finite and the duration > 0"};
  return append(std::make_unique<ConstantSpeedTrajectory>(end_pose_, v_mps, w_radps), duration_s);
}

std::optional<TrajectoryError> SequenceTrajectory::speed_step(double v_mps, double w_radps,
                                                              double hold_s,
                                                              const SpeedLimits& limits,
                                                              const MotionLimits& turn_limits) {
  auto p =
      IntegratedSpeedTrajectory::speed_step(end_pose_, end_eta_.x(), end_eta_.y(), v_mps, w_radps,
                                            hold_s, limits.a_long_max_mps2, turn_limits.a_max);
  if (!p.ok()) return piece_error(pieces_.size(), "speed", p.error());
  const double T = p.value().duration_s();
  return append(std::make_unique<IntegratedSpeedTrajectory>(std::move(p).value()), T);
}

std::optional<TrajectoryError> SequenceTrajectory::chirp(double amplitude_mps,
                                                         double amplitude_radps, double f0_hz,
                                                         double f1_hz, double duration_s) {
  auto p = IntegratedSpeedTrajectory::chirp(end_pose_, end_eta_.x(), end_eta_.y(), amplitude_mps,
                                            amplitude_radps, f0_hz, f1_hz, duration_s);
  if (!p.ok()) return piece_error(pieces_.size(), "chirp", p.error());
  const double T = p.value().duration_s();
  return append(std::make_unique<IntegratedSpeedTrajectory>(std::move(p).value()), T);
}

Reference SequenceTrajectory::at(double t_s) const noexcept {
  // after the last piece: rest at the end pose
  if (pieces_.empty() || t_s >= t_end_) {
    Reference r;
    r.pose = end_pose_;
    return r;
  }
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t_s,
                                   [](double t, const Piece& p) { return t < p.t0_s; });
  const Piece& p = it == pieces_.begin() ? pieces_.front() : *(it - 1);
  return p.traj->at(std::max(0.0, t_s - p.t0_s));
}

}  // namespace wheeltwin::control
