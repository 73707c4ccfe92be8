#include "wheeltwin/scenario/reference_builder.hpp"

#include <optional>

#include "wheeltwin/control/trajectory/sequence_trajectory.hpp"
#include "wheeltwin/control/trajectory/turn_on_spot_trajectory.hpp"

namespace wheeltwin::scenario {

namespace control = wheeltwin::control;
using Built = control::TrajectoryResult<std::unique_ptr<control::ReferenceTrajectory>>;

namespace {

Eigen::Vector3d vec(const Pose2& p) {
  return {p.x_m, p.y_m, p.heading_rad};
}

template <typename T>
Built own(control::TrajectoryResult<T> r) {
  if (!r.ok()) return r.error();
  return std::unique_ptr<control::ReferenceTrajectory>(std::make_unique<T>(std::move(r).value()));
}

Built from_path(control::TrajectoryResult<control::BezierPath> path,
                const control::SpeedLimits& l) {
  if (!path.ok()) return path.error();
  return own(control::PathTrajectory::plan(std::move(path).value(), l));
}

// one build per reference type
Built build(const ConstantReference& r, const Pose2& initial) {
  return std::unique_ptr<control::ReferenceTrajectory>(
      std::make_unique<control::ConstantSpeedTrajectory>(vec(r.start.value_or(initial)), r.v_mps,
                                                         r.w_radps));
}

Built build(const CircleReference& r, const Pose2&) {
  return std::unique_ptr<control::ReferenceTrajectory>(
      std::make_unique<control::LissajousTrajectory>(control::LissajousTrajectory::circle(
          r.center_x_m, r.center_y_m, r.radius_m, r.v_mps, r.phase_rad, r.ccw)));
}

Built build(const LissajousReference& r, const Pose2&) {
  const control::LissajousTrajectory::Params p{r.x0_m,  r.y0_m, r.A_m,     r.a_radps,
                                               r.p_rad, r.B_m,  r.b_radps, r.q_rad};
  return std::unique_ptr<control::ReferenceTrajectory>(
      std::make_unique<control::LissajousTrajectory>(p));
}

Built build(const HoldReference& r, const Pose2&) {
  return std::unique_ptr<control::ReferenceTrajectory>(
      std::make_unique<control::HoldPoseTrajectory>(vec(r.pose)));
}

Built build(const StraightReference& r, const Pose2& initial) {
  return own(
      control::PathTrajectory::straight(vec(r.start.value_or(initial)), r.distance_m, r.limits));
}

Built build(const TurnReference& r, const Pose2& initial) {
  return own(control::TurnOnSpotTrajectory::plan(vec(r.start.value_or(initial)), r.angle_rad,
                                                 r.turn_limits));
}

Built build(const PathReference& r, const Pose2&) {
  return from_path(control::BezierPath::from_waypoints(r.waypoints), r.limits);
}

Built build(const BezierReference& r, const Pose2&) {
  return from_path(control::BezierPath::from_control_points(r.control_points, r.continuity),
                   r.limits);
}

// one append per sequence step kind; r holds the limits the steps plan with
using Appended = std::optional<control::TrajectoryError>;
using Seq = control::SequenceTrajectory;
Appended append(Seq& q, const SequenceReference& r, const StraightStep& st) {
  return q.go_straight(st.distance_m, r.limits);
}
Appended append(Seq& q, const SequenceReference& r, const TurnStep& st) {
  return q.turn(st.angle_rad, r.turn_limits);
}
Appended append(Seq& q, const SequenceReference&, const HoldStep& st) {
  return q.hold(st.duration_s);
}
Appended append(Seq& q, const SequenceReference&, const ConstantStep& st) {
  return q.constant_speed(st.v_mps, st.w_radps, st.duration_s);
}
Appended append(Seq& q, const SequenceReference& r, const SpeedStep& st) {
  return q.speed_step(st.v_mps, st.w_radps, st.duration_s, r.limits, r.turn_limits);
}
Appended append(Seq& q, const SequenceReference&, const ChirpStep& st) {
  return q.chirp(st.amplitude_mps, st.amplitude_radps, st.f0_hz, st.f1_hz, st.duration_s);
}
Appended append(Seq& q, const SequenceReference& r, const PathStep& st) {
  return q.follow(st.waypoints, r.limits);
}

Built build(const SequenceReference& r, const Pose2& initial) {
  auto seq = std::make_unique<Seq>(vec(r.start.value_or(initial)));
  for (const SequenceStep& st : r.steps) {
    const Appended e = std::visit([&](const auto& k) { return append(*seq, r, k); }, st.kind);
    if (e) return *e;
  }
  return std::unique_ptr<control::ReferenceTrajectory>(std::move(seq));
}

}  // namespace

Built build_reference(const ReferenceSpec& r, const Pose2& initial) {
  return std::visit([&initial](const auto& k) { return build(k, initial); }, r.kind);
}

}  // namespace wheeltwin::scenario
