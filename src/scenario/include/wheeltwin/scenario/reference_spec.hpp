// The `reference` block of a scenario: which trajectory the reference chair's axle midpoint
// P_r follows, as plain parameters. build_reference() turns it into a trajectory.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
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

/// One piece of a `sequence` reference.
struct SequenceStep {
  std::string kind;                 ///< straight | turn | hold | constant | speed | chirp | path
  double distance_m = 0.0;          ///< straight
  double angle_rad = 0.0;           ///< turn (positive: counter-clockwise)
  double duration_s = 0.0;          ///< hold, constant, speed (hold after the ramp), chirp
  double v_mps = 0.0;               ///< constant, speed
  double w_radps = 0.0;             ///< constant, speed
  double amplitude_mps = 0.0;       ///< chirp
  double amplitude_radps = 0.0;     ///< chirp
  double f0_hz = 0.0, f1_hz = 0.0;  ///< chirp: start and end frequency
  std::vector<control::Waypoint> waypoints;  ///< path: waypoints after the current pose
  int line = 0;                              ///< Line of the step in the file (for errors).
};

/// The reference trajectory of the axle midpoint P_r.
struct ReferenceSpec {
  /// constant | circle | lissajous | hold | straight | turn | path | bezier | sequence
  std::string type = "constant";
  // constant: body speeds from `start` (default: the initial pose)
  double v_mps = 0.0;          ///< Reference speed [m/s] (constant, circle).
  double w_radps = 0.0;        ///< Reference yaw rate [rad/s] (constant).
  std::optional<Pose2> start;  ///< Start pose (constant, straight, turn, sequence).
  // circle
  double center_x_m = 0.0, center_y_m = 0.0, radius_m = 1.0, phase_rad = 0.0;
  bool ccw = true;
  // lissajous: x = x0 + A sin(a t + p), y = y0 + B sin(b t + q)
  double x0_m = 0.0, y0_m = 0.0, A_m = 0.0, a_radps = 0.0, p_rad = 0.0, B_m = 0.0, b_radps = 0.0,
         q_rad = 0.0;
  // hold
  Pose2 pose{};  ///< Pose to hold (hold).
  // straight, turn
  double distance_m = 0.0;  ///< straight [m]
  double angle_rad = 0.0;   ///< turn [rad]
  // path (waypoints -> Bezier) and bezier (explicit control points)
  std::vector<control::Waypoint> waypoints;
  std::vector<Eigen::Vector2d> control_points;
  control::Continuity continuity = control::Continuity::kG1;
  // sequence
  std::vector<SequenceStep> steps;
  // limits of the planned types (straight, path, bezier, sequence) and of turns
  control::SpeedLimits limits{};
  control::MotionLimits turn_limits{0.8, 1.0, 3.0};
  int line = 0;  ///< Line of the `reference` key in the file (0: unknown), for errors.
};

}  // namespace wheeltwin::scenario
