#include "reference_loader.hpp"

#include "reference_checks.hpp"
#include "wheeltwin/scenario/reference_builder.hpp"

namespace wheeltwin::scenario {
namespace {

// a path length: positive, at most the longest reference
NumberRule length_rule() {
  return in_range(1e-6, kMaxReferenceLength_m);
}

Pose2 read_pose(MapReader& r) {
  Pose2 p;
  p.x_m = r.required_number("x_m", magnitude_at_most(kMaxCoordinate_m));
  p.y_m = r.required_number("y_m", magnitude_at_most(kMaxCoordinate_m));
  p.heading_rad = r.angle("heading", true).value_or(0.0);
  return p;
}

control::SpeedLimits read_limits(MapReader& parent) {
  control::SpeedLimits l;
  MapReader r(parent.node("limits"), parent.child_path("limits"), parent.log());
  l.v_max_mps = r.number("v_max_mps", l.v_max_mps, in_range(0.01, 3.0));
  l.a_long_max_mps2 = r.number("a_long_max_mps2", l.a_long_max_mps2, in_range(0.01, 5.0));
  l.jerk_max_mps3 = r.number("jerk_max_mps3", l.jerk_max_mps3, in_range(0.01, 50.0));
  l.a_lat_max_mps2 = r.number("a_lat_max_mps2", l.a_lat_max_mps2, in_range(0.01, 5.0));
  l.w_max_radps = r.optional_number("w_max_radps", in_range(0.01, 6.0)).value_or(l.w_max_radps);
  l.w_dot_max_radps2 =
      r.optional_number("w_dot_max_radps2", in_range(0.01, 20.0)).value_or(l.w_dot_max_radps2);
  r.done();
  return l;
}

control::MotionLimits read_turn_limits(MapReader& parent) {
  control::MotionLimits l{0.8, 1.0, 3.0};
  MapReader r(parent.node("turn_limits"), parent.child_path("turn_limits"), parent.log());
  l.v_max = r.number("w_max_radps", l.v_max, in_range(0.01, 6.0));
  l.a_max = r.number("w_dot_max_radps2", l.a_max, in_range(0.01, 20.0));
  l.j_max = r.number("w_ddot_max_radps3", l.j_max, in_range(0.01, 200.0));
  r.done();
  return l;
}

std::vector<control::Waypoint> read_waypoints(MapReader& parent, const std::string& key,
                                              std::size_t min_count) {
  std::vector<control::Waypoint> out;
  const YAML::Node list = parent.node(key);
  const std::string path = parent.child_path(key);
  if (!list.IsDefined()) {
    parent.missing(key);
    return out;
  }
  if (!list.IsSequence()) {
    parent.log().add(list, path, "must be a list of waypoints {x_m, y_m, heading_deg}");
    return out;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader w(list[i], path + "[" + std::to_string(i) + "]", parent.log());
    control::Waypoint p;
    p.x_m = w.required_number("x_m", magnitude_at_most(kMaxCoordinate_m));
    p.y_m = w.required_number("y_m", magnitude_at_most(kMaxCoordinate_m));
    p.heading_rad = w.angle("heading", true).value_or(0.0);
    p.leg_in_m = w.number("leg_in_m", 0.0, in_range(0.0, kMaxCoordinate_m));
    p.leg_out_m = w.number("leg_out_m", 0.0, in_range(0.0, kMaxCoordinate_m));
    if (auto k = w.optional_number("curvature_1pm", in_range(-50.0, 50.0))) p.curvature_1pm = k;
    w.done();
    out.push_back(p);
  }
  if (out.size() < min_count) {
    parent.log().add(list, path, "needs at least " + std::to_string(min_count) + " waypoints");
  }
  return out;
}

// the names of a variant's kinds as messages list them: "a, b, c"
template <class Variant>
std::string kind_list() {
  std::string list;
  for (const std::string& n : kind_names<Variant>()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// each step kind's own keys
void read_step(MapReader& s, StraightStep& st) {
  st.distance_m = s.required_number("distance_m", length_rule());
}
void read_step(MapReader& s, TurnStep& st) {
  st.angle_rad = s.angle("angle", true).value_or(0.0);
}
void read_step(MapReader& s, HoldStep& st) {
  st.duration_s = s.required_number("duration_s", in_range(1e-6, 3600.0));
}
void read_step(MapReader& s, ConstantStep& st) {
  st.v_mps = s.number("v_mps", 0.0, in_range(-3.0, 3.0));
  st.w_radps = s.number("w_radps", 0.0, in_range(-6.0, 6.0));
  st.duration_s = s.required_number("duration_s", in_range(1e-6, 3600.0));
}
void read_step(MapReader& s, SpeedStep& st) {
  st.v_mps = s.number("v_mps", 0.0, in_range(-3.0, 3.0));
  st.w_radps = s.number("w_radps", 0.0, in_range(-6.0, 6.0));
  st.duration_s = s.number("duration_s", 0.0, in_range(0.0, 3600.0));
}
void read_step(MapReader& s, ChirpStep& st) {
  st.amplitude_mps = s.number("amplitude_mps", 0.0, in_range(-3.0, 3.0));
  st.amplitude_radps = s.number("amplitude_radps", 0.0, in_range(-6.0, 6.0));
  st.f0_hz = s.required_number("f0_hz", in_range(1e-3, 50.0));
  st.f1_hz = s.required_number("f1_hz", in_range(1e-3, 50.0));
  st.duration_s = s.required_number("duration_s", in_range(1e-3, 3600.0));
}
void read_step(MapReader& s, PathStep& st) {
  st.waypoints = read_waypoints(s, "waypoints", 1);
}

std::vector<SequenceStep> read_sequence(MapReader& r) {
  std::vector<SequenceStep> steps;
  const YAML::Node list = r.node("steps");
  const std::string path = r.child_path("steps");
  if (!list.IsDefined() || !list.IsSequence() || list.size() == 0) {
    r.log().add_at(list.IsDefined() ? list.Mark() : r.self().Mark(), path, "",
                   "must be a non-empty list of steps, each one of " + kind_list<StepKind>());
    return steps;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string sp = path + "[" + std::to_string(i) + "]";
    const YAML::Node item = list[i];
    if (!item.IsMap() || item.size() != 1) {
      r.log().add(item, sp, "must be a mapping with exactly one of: " + kind_list<StepKind>());
      continue;
    }
    const std::string name = item.begin()->first.Scalar();
    MapReader s(item.begin()->second, sp + "." + name, r.log());
    std::optional<StepKind> kind = make_kind<StepKind>(name);
    if (!kind) {
      r.log().add_at(item.begin()->first.Mark(), sp, name,
                     "must be one of: " + kind_list<StepKind>());
      continue;
    }
    std::visit([&s](auto& st) { read_step(s, st); }, *kind);
    s.done();
    steps.push_back(SequenceStep{std::move(*kind), item.Mark().line + 1});
  }
  return steps;
}

// each reference type's own keys
void read_kind(MapReader& r, ConstantReference& k) {
  k.v_mps = r.number("v_mps", 0.0, in_range(-3.0, 3.0));
  k.w_radps = r.number("w_radps", 0.0, in_range(-6.0, 6.0));
}
void read_kind(MapReader& r, CircleReference& k) {
  k.center_x_m = r.number("center_x_m", 0.0, magnitude_at_most(kMaxCoordinate_m));
  k.center_y_m = r.number("center_y_m", 0.0, magnitude_at_most(kMaxCoordinate_m));
  k.radius_m = r.required_number("radius_m", in_range(1e-3, kMaxCoordinate_m));
  k.v_mps = r.required_number("v_mps", in_range(0.0, 3.0));
  k.phase_rad = r.angle("phase", false).value_or(0.0);
  k.ccw = r.boolean("ccw", true);
}
void read_kind(MapReader& r, LissajousReference& k) {
  k.x0_m = r.number("x0_m", 0.0, magnitude_at_most(kMaxCoordinate_m));
  k.y0_m = r.number("y0_m", 0.0, magnitude_at_most(kMaxCoordinate_m));
  k.A_m = r.required_number("A_m", magnitude_at_most(kMaxCoordinate_m));
  k.a_radps = r.required_number("a_radps", magnitude_at_most(kMaxReferenceYawRate_radps));
  k.p_rad = r.number("p_rad", 0.0, magnitude_at_most(kMaxAngle_rad));
  k.B_m = r.required_number("B_m", magnitude_at_most(kMaxCoordinate_m));
  k.b_radps = r.required_number("b_radps", magnitude_at_most(kMaxReferenceYawRate_radps));
  k.q_rad = r.number("q_rad", 0.0, magnitude_at_most(kMaxAngle_rad));
}
void read_kind(MapReader& r, HoldReference& k) {
  k.pose = read_pose_node(r, "pose");
}
void read_kind(MapReader& r, StraightReference& k) {
  k.distance_m = r.required_number("distance_m", length_rule());
}
void read_kind(MapReader& r, TurnReference& k) {
  k.angle_rad = r.angle("angle", true).value_or(0.0);
}
void read_kind(MapReader& r, PathReference& k) {
  k.waypoints = read_waypoints(r, "waypoints", 2);
}
void read_kind(MapReader& r, BezierReference& k) {
  const YAML::Node pts = r.node("control_points");
  const std::string cont = r.string("continuity", "G1", {"G1", "G2"});
  k.continuity = cont == "G2" ? control::Continuity::kG2 : control::Continuity::kG1;
  if (!pts.IsSequence() || pts.size() < 4 || (pts.size() - 1) % 3 != 0) {
    r.log().add_at(pts.IsDefined() ? pts.Mark() : r.self().Mark(), "reference.control_points", "",
                   "must be a list of 3n+1 points [x_m, y_m] (n >= 1 cubic segments)");
    return;
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const YAML::Node p = pts[i];
    double x = 0, y = 0;
    if (!p.IsSequence() || p.size() != 2 || !YAML::convert<double>::decode(p[0], x) ||
        !YAML::convert<double>::decode(p[1], y) || !(std::abs(x) <= kMaxCoordinate_m) ||
        !(std::abs(y) <= kMaxCoordinate_m)) {
      r.log().add(p, "reference.control_points[" + std::to_string(i) + "]",
                  "must be a point [x_m, y_m] of two numbers in [-1e5, 1e5]");
      continue;
    }
    k.control_points.emplace_back(x, y);
  }
}
void read_kind(MapReader& r, SequenceReference& k) {
  k.steps = read_sequence(r);
}

// a type's own keys, then the keys types share: start, limits, turn_limits
template <class Kind>
void read_type(MapReader& r, Kind& k) {
  read_kind(r, k);
  if constexpr (requires { k.start; }) {
    if (r.has("start")) k.start = read_pose_node(r, "start");
  }
  if constexpr (requires { k.limits; }) k.limits = read_limits(r);
  if constexpr (requires { k.turn_limits; }) k.turn_limits = read_turn_limits(r);
}

}  // namespace

Pose2 read_pose_node(MapReader& parent, const std::string& key) {
  MapReader r(parent.node(key), parent.child_path(key), parent.log(), parent.self().Mark());
  Pose2 p = read_pose(r);
  r.done();
  return p;
}

ReferenceSpec read_reference(MapReader& parent, const Pose2& initial, double duration_s) {
  ReferenceSpec ref;
  if (!parent.has("reference")) {
    parent.missing("reference");
    parent.node("reference");
    return ref;
  }
  const YAML::Node node = parent.node("reference");
  MapReader r(node, "reference", parent.log());
  // an unknown or missing type reads nothing more: its other keys are reported unknown
  const std::string type = r.required_string("type", kind_names<ReferenceKind>());
  if (std::optional<ReferenceKind> kind = make_kind<ReferenceKind>(type)) {
    ref.kind = std::move(*kind);
    std::visit([&r](auto& k) { read_type(r, k); }, ref.kind);
  }
  r.done();

  // geometry and limits: build the trajectory once, report what its generator rejects
  if (parent.log().empty() && reference_length_bound_m(ref, initial) > kMaxReferenceLength_m) {
    parent.log().add_at(node.Mark(), "reference", "",
                        "spans more than 20000 m (the longest reference a run can follow)");
  }
  if (parent.log().empty()) {
    const auto built = build_reference(ref, initial);
    if (built.ok()) {
      const std::string bad = reference_value_problem(*built.value(), duration_s);
      if (!bad.empty()) parent.log().add_at(node.Mark(), "reference", "", bad);
    } else {
      const control::TrajectoryError& e = built.error();
      std::string where = "reference";
      YAML::Mark mark = node.Mark();
      const auto* seq = std::get_if<SequenceReference>(&ref.kind);
      if (seq != nullptr && e.segment >= 0 &&
          static_cast<std::size_t>(e.segment) < seq->steps.size()) {
        where = "reference.steps[" + std::to_string(e.segment) + "]";
        mark = node["steps"][static_cast<std::size_t>(e.segment)].Mark();
      } else if (std::holds_alternative<PathReference>(ref.kind) && e.segment >= 0) {
        where = "reference.waypoints[" + std::to_string(e.segment) + "]";
        mark = node["waypoints"][static_cast<std::size_t>(e.segment)].Mark();
      }
      parent.log().add_at(mark, where, "", e.message());
    }
  }
  return ref;
}

}  // namespace wheeltwin::scenario
