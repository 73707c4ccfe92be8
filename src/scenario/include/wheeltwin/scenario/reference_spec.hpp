// The `reference` block of a scenario: which trajectory the reference chair's axle midpoint
// P_r follows, as plain parameters of its type. build_reference() turns it into a trajectory.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "wheeltwin/control/trajectory/bezier_path.hpp"
#include "wheeltwin/control/trajectory/path_trajectory.hpp"
#include "wheeltwin/control/trajectory/speed_profile.hpp"

namespace wheeltwin::scenario {

/// A planar pose [m, m, rad].
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

// The reference types and the sequence step kinds are variants of one struct per kind, each
// holding only its own parameters and naming itself (kName, the word files use); the loader
// builds the alternative a file names and visit() reaches its fields.

/// A sequence step: straight ahead by distance_m, planned with the sequence's limits.
struct StraightStep {
  static constexpr const char* kName = "straight";
  double distance_m = 0.0;  ///< [m]
};

/// A sequence step: turn on the spot by angle_rad (positive: counter-clockwise).
struct TurnStep {
  static constexpr const char* kName = "turn";
  double angle_rad = 0.0;  ///< [rad]
};

/// A sequence step: hold the current pose.
struct HoldStep {
  static constexpr const char* kName = "hold";
  double duration_s = 0.0;  ///< [s]
};

/// A sequence step: constant body speeds from the current pose.
struct ConstantStep {
  static constexpr const char* kName = "constant";
  double v_mps = 0.0;       ///< [m/s]
  double w_radps = 0.0;     ///< [rad/s]
  double duration_s = 0.0;  ///< [s]
};

/// A sequence step: ramp to body speeds within the limits, then hold them for duration_s.
struct SpeedStep {
  static constexpr const char* kName = "speed";
  double v_mps = 0.0;       ///< [m/s]
  double w_radps = 0.0;     ///< [rad/s]
  double duration_s = 0.0;  ///< Hold after the ramp [s].
};

/// A sequence step: a linear chirp on the body speeds.
struct ChirpStep {
  static constexpr const char* kName = "chirp";
  double amplitude_mps = 0.0;       ///< [m/s]
  double amplitude_radps = 0.0;     ///< [rad/s]
  double f0_hz = 0.0, f1_hz = 0.0;  ///< Start and end frequency [Hz].
  double duration_s = 0.0;          ///< [s]
};

/// A sequence step: follow waypoints after the current pose.
struct PathStep {
  static constexpr const char* kName = "path";
  std::vector<control::Waypoint> waypoints;
};

/// The kinds of sequence step, in the order messages list them.
using StepKind =
    std::variant<StraightStep, TurnStep, HoldStep, ConstantStep, SpeedStep, ChirpStep, PathStep>;

/// One piece of a `sequence` reference.
struct SequenceStep {
  StepKind kind;
  int line = 0;  ///< Line of the step in the file (for errors).
};

/// Constant body speeds from `start` (default: the initial pose).
struct ConstantReference {
  static constexpr const char* kName = "constant";
  double v_mps = 0.0;          ///< [m/s]
  double w_radps = 0.0;        ///< [rad/s]
  std::optional<Pose2> start;  ///< Start pose (default: the initial pose).
};

/// A circle at constant speed.
struct CircleReference {
  static constexpr const char* kName = "circle";
  double center_x_m = 0.0, center_y_m = 0.0, radius_m = 1.0;  ///< [m]
  double v_mps = 0.0;                                         ///< [m/s]
  double phase_rad = 0.0;                                     ///< Start angle [rad].
  bool ccw = true;
};

/// x = x0 + A sin(a t + p), y = y0 + B sin(b t + q).
struct LissajousReference {
  static constexpr const char* kName = "lissajous";
  double x0_m = 0.0, y0_m = 0.0, A_m = 0.0, a_radps = 0.0, p_rad = 0.0, B_m = 0.0, b_radps = 0.0,
         q_rad = 0.0;
};

/// Hold a pose.
struct HoldReference {
  static constexpr const char* kName = "hold";
  Pose2 pose{};
};

/// Straight ahead by distance_m, planned within limits.
struct StraightReference {
  static constexpr const char* kName = "straight";
  double distance_m = 0.0;  ///< [m]
  std::optional<Pose2> start;
  control::SpeedLimits limits{};
};

/// Turn on the spot by angle_rad within turn_limits.
struct TurnReference {
  static constexpr const char* kName = "turn";
  double angle_rad = 0.0;  ///< [rad]
  std::optional<Pose2> start;
  control::MotionLimits turn_limits{0.8, 1.0, 3.0};
};

/// Waypoints joined by Bezier segments, planned within limits.
struct PathReference {
  static constexpr const char* kName = "path";
  std::vector<control::Waypoint> waypoints;
  control::SpeedLimits limits{};
};

/// Explicit cubic Bezier control points, planned within limits.
struct BezierReference {
  static constexpr const char* kName = "bezier";
  std::vector<Eigen::Vector2d> control_points;
  control::Continuity continuity = control::Continuity::kG1;
  control::SpeedLimits limits{};
};

/// Steps one after the other from `start`.
struct SequenceReference {
  static constexpr const char* kName = "sequence";
  std::vector<SequenceStep> steps;
  std::optional<Pose2> start;
  control::SpeedLimits limits{};
  control::MotionLimits turn_limits{0.8, 1.0, 3.0};
};

/// The reference types, in the order messages list them.
using ReferenceKind = std::variant<ConstantReference, CircleReference, LissajousReference,
                                   HoldReference, StraightReference, TurnReference, PathReference,
                                   BezierReference, SequenceReference>;

/// The reference trajectory of the axle midpoint P_r.
struct ReferenceSpec {
  ReferenceKind kind;  ///< Its type and that type's parameters.
  int line = 0;        ///< Line of the `reference` key in the file (0: unknown), for errors.
};

/// The name a file gives the alternative v holds (a kind's kName).
template <class Variant>
const char* kind_name(const Variant& v) noexcept {
  return std::visit([](const auto& k) noexcept { return std::decay_t<decltype(k)>::kName; }, v);
}

/// Every kind name of Variant, in alternative order.
template <class Variant>
std::vector<std::string> kind_names() {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    return std::vector<std::string>{std::variant_alternative_t<I, Variant>::kName...};
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
}

/// The default of the alternative named name; nullopt when none has that name.
template <class Variant>
std::optional<Variant> make_kind(std::string_view name) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    std::optional<Variant> out;
    ((!out && name == std::variant_alternative_t<I, Variant>::kName
          ? void(out.emplace(std::in_place_index<I>))
          : void()),
     ...);
    return out;
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
}

/// The name of s's reference type.
inline const char* type_name(const ReferenceSpec& s) noexcept {
  return kind_name(s.kind);
}

}  // namespace wheeltwin::scenario
