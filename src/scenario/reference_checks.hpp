// Checks of a reference beyond each key's own range: the length it spans before it is built
// (building costs time and memory in proportion), and the values it takes once built.
#pragma once

#include <string>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/scenario/reference_spec.hpp"

namespace wheeltwin::scenario {

/// Longest reference path [m]: a chair at its top speed of 3 m/s for the longest run of 3600 s
/// covers 10.8 km.
inline constexpr double kMaxReferenceLength_m = 2e4;
/// Largest reference speed |v_r| [m/s] and yaw rate |w_r| [rad/s] (the chair's own limits are
/// 3 m/s and 6 rad/s; every reference type with a speed key is ranged the same).
inline constexpr double kMaxReferenceSpeed_mps = 3.0;
inline constexpr double kMaxReferenceYawRate_radps = 6.0;

/// An upper bound of the path length of spec [m] (the control polygon of a Bezier curve, the
/// polyline through waypoints and their legs, the straights of a sequence); 0 for the types
/// that are not paths.
double reference_length_bound_m(const ReferenceSpec& spec, const Pose2& initial);

/// The first violation of the reference's values over [0, duration_s]: a non-finite pose,
/// speed or derivative, or a speed above the limits, worded with its time; empty when none.
/// Evaluates at most 10001 evenly spaced times.
std::string reference_value_problem(const control::ReferenceTrajectory& ref, double duration_s);

}  // namespace wheeltwin::scenario
