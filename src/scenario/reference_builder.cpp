#include "wheeltwin/scenario/reference_builder.hpp"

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

}  // namespace

Built build_reference(const ReferenceSpec& r, const Pose2& initial) {
  const Pose2 start = r.start.value_or(initial);
  if (r.type == "constant") {
    return std::unique_ptr<control::ReferenceTrajectory>(
        std::make_unique<control::ConstantSpeedTrajectory>(vec(start), r.v_mps, r.w_radps));
  }
  if (r.type == "circle") {
    return std::unique_ptr<control::ReferenceTrajectory>(
        std::make_unique<control::LissajousTrajectory>(control::LissajousTrajectory::circle(
            r.center_x_m, r.center_y_m, r.radius_m, r.v_mps, r.phase_rad, r.ccw)));
  }
  if (r.type == "lissajous") {
    control::LissajousTrajectory::Params p;
    p.x0_m = r.x0_m;
    p.y0_m = r.y0_m;
    p.A_m = r.A_m;
    p.a_radps = r.a_radps;
    p.p_rad = r.p_rad;
    p.B_m = r.B_m;
    p.b_radps = r.b_radps;
    p.q_rad = r.q_rad;
    return std::unique_ptr<control::ReferenceTrajectory>(
        std::make_unique<control::LissajousTrajectory>(p));
  }
  if (r.type == "hold") {
    return std::unique_ptr<control::ReferenceTrajectory>(
        std::make_unique<control::HoldPoseTrajectory>(vec(r.pose)));
  }
  if (r.type == "straight")
    return own(control::PathTrajectory::straight(vec(start), r.distance_m, r.limits));
  if (r.type == "turn")
    return own(control::TurnOnSpotTrajectory::plan(vec(start), r.angle_rad, r.turn_limits));
  if (r.type == "path")
    return from_path(control::BezierPath::from_waypoints(r.waypoints), r.limits);
  if (r.type == "bezier") {
    return from_path(control::BezierPath::from_control_points(r.control_points, r.continuity),
                     r.limits);
  }
  if (r.type == "sequence") {
    auto seq = std::make_unique<control::SequenceTrajectory>(vec(start));
    for (const SequenceStep& st : r.steps) {
      std::optional<control::TrajectoryError> e;
      if (st.kind == "straight") e = seq->go_straight(st.distance_m, r.limits);
      if (st.kind == "turn") e = seq->turn(st.angle_rad, r.turn_limits);
      if (st.kind == "hold") e = seq->hold(st.duration_s);
      if (st.kind == "constant") e = seq->constant_speed(st.v_mps, st.w_radps, st.duration_s);
      if (st.kind == "speed")
        e = seq->speed_step(st.v_mps, st.w_radps, st.duration_s, r.limits, r.turn_limits);
      if (st.kind == "chirp")
        e = seq->chirp(st.amplitude_mps, st.amplitude_radps, st.f0_hz, st.f1_hz, st.duration_s);
      if (st.kind == "path") e = seq->follow(st.waypoints, r.limits);
      if (e) return *e;
    }
    return std::unique_ptr<control::ReferenceTrajectory>(std::move(seq));
  }
  return control::TrajectoryError{-1, "unknown reference type '" + r.type + "'"};
}

}  // namespace wheeltwin::scenario
