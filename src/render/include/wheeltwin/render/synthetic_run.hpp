// A synthetic run directory (a box chair driving a circle), for tests, benchmarks and demos
// of the renderer before real runs exist.
#pragma once

#include <filesystem>
#include <string>

namespace wheeltwin::render {

/// Shape of a synthetic run. The chair's axle point P drives a circle of radius_m from the
/// origin heading +x at speed_mps (counter-clockwise); C is d_m ahead of P; the reference
/// is the same motion lag_s later in time (so it leads the chair).
struct SyntheticRunSpec {
  double duration_s = 4.0;    ///< Run length [s].
  double log_rate_hz = 50.0;  ///< Rows per second [1/s].
  double speed_mps = 0.5;     ///< Speed of P [m/s].
  double radius_m = 1.5;      ///< Circle radius of P [m].
  double d_m = 0.1;           ///< C ahead of P [m].
  double lag_s = 2.0;         ///< The reference leads by this time [s].
  double offset_y_m = 0.0;    ///< Whole run shifted along y [m] (to tell runs apart).
  bool road = true;           ///< Write road.json: a wet rectangle x 1..2.5, y -0.5..1 m, an icy
                              ///< pentagon, a ramp and two obstacle outlines (one appearing at
                              ///< 1 s).
  std::string controller = "synthetic";
  /// MJCF to drive instead of the built-in box chair; empty: the box chair. Its free joint
  /// `root` carries the pose (P at the root's qpos0 height), hinges named wheel_right_joint /
  /// wheel_left_joint (or spin_r / spin_l) spin with the wheel speeds, all else stays at qpos0.
  std::filesystem::path model;
};

/// The chassis box of the synthetic chair in the chassis frame (origin at P, which rides
/// kSyntheticAxleHeight_m above the floor): centre and half sizes [m]. Its colour is pure
/// green (0, 1, 0); the synthetic model has nq = 9 (free joint, two wheel hinges).
inline constexpr double kSyntheticAxleHeight_m = 0.17;
inline constexpr double kSyntheticBoxCentre_m[3] = {0.1, 0.0, 0.18};
inline constexpr double kSyntheticBoxHalf_m[3] = {0.35, 0.3, 0.1};

/// Writes timeseries.csv, replay.csv, summary.json (and road.json) into `dir`, creating it,
/// plus model.xml when spec.model is empty. False with an error when a file cannot be
/// written or spec.model does not load or has no free joint.
bool write_synthetic_run(const std::filesystem::path& dir, const SyntheticRunSpec& spec,
                         std::string& error);

}  // namespace wheeltwin::render
