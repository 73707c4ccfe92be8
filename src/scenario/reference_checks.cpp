#include "reference_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wheeltwin::scenario {
namespace {

double polyline_m(const std::vector<control::Waypoint>& w, double x, double y) {
  double len = 0.0;
  for (const control::Waypoint& p : w) {
    len += std::hypot(p.x_m - x, p.y_m - y) + p.leg_in_m + p.leg_out_m;
    x = p.x_m;
    y = p.y_m;
  }
  return len;
}

std::string at_time(const char* what, double v, double t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %g at t = %g s", what, v, t);
  return buf;
}

}  // namespace

double reference_length_bound_m(const ReferenceSpec& spec, const Pose2& initial) {
  if (const auto* k = std::get_if<StraightReference>(&spec.kind)) return k->distance_m;
  if (const auto* k = std::get_if<PathReference>(&spec.kind))
    return polyline_m(k->waypoints, initial.x_m, initial.y_m);
  if (const auto* k = std::get_if<BezierReference>(&spec.kind)) {
    double len = 0.0;
    for (std::size_t i = 1; i < k->control_points.size(); ++i)
      len += (k->control_points[i] - k->control_points[i - 1]).norm();
    return len;
  }
  if (const auto* k = std::get_if<SequenceReference>(&spec.kind)) {
    double len = 0.0;
    for (const SequenceStep& st : k->steps) {
      if (const auto* s = std::get_if<StraightStep>(&st.kind)) len += s->distance_m;
      if (const auto* p = std::get_if<PathStep>(&st.kind); p && !p->waypoints.empty())
        len += polyline_m(p->waypoints, p->waypoints[0].x_m, p->waypoints[0].y_m);
    }
    return len;
  }
  return 0.0;
}

std::string reference_value_problem(const control::ReferenceTrajectory& ref, double duration_s) {
  constexpr int kSamples = 10000;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = duration_s * i / kSamples;
    const control::Reference r = ref.at(t);
    if (!r.pose.allFinite()) return at_time("is not finite: pose x_r", r.pose.x(), t);
    if (!r.eta.allFinite() || !r.eta_dot.allFinite() || !r.eta_ddot.allFinite()) {
      return at_time("is not finite: speed v_r", r.eta.x(), t);
    }
    if (std::abs(r.eta.x()) > kMaxReferenceSpeed_mps * (1 + 1e-9)) {
      return at_time("exceeds the 3 m/s speed limit: v_r [m/s] =", r.eta.x(), t);
    }
    if (std::abs(r.eta.y()) > kMaxReferenceYawRate_radps * (1 + 1e-9)) {
      return at_time("exceeds the 6 rad/s yaw-rate limit: w_r [rad/s] =", r.eta.y(), t);
    }
  }
  return "";
}

}  // namespace wheeltwin::scenario
