// A Bezier path driven with a jerk-limited speed profile whose speed the curvature caps:
// the time-indexed reference of the axle midpoint P (dissertation ch. 7).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <utility>

#include "wheeltwin/control/trajectory/bezier_path.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/trajectory/speed_profile.hpp"

namespace wheeltwin::control {

/// Limits of driving along a path.
///
/// Defaults: 1.0 m/s is a typical indoor power-wheelchair speed. 1.0 m/s^2 longitudinal
/// acceleration and 2.0 m/s^3 jerk lie inside the passenger-comfort ranges surveyed by
/// Hoberock (1977, "A survey of longitudinal acceleration comfort studies in ground
/// transportation vehicles", J. Dyn. Sys. Meas. Control 99(2):76-84: about 0.11-0.15 g and a
/// jerk of about 0.3 g/s). 0.8 m/s^2 lateral acceleration is below the roughly 0.1 g that
/// vehicle ride-comfort work treats as comfortable for seated passengers, lowered because a
/// wheelchair user has little lateral support (a value to confirm with clinical guidance).
struct SpeedLimits {
  double v_max_mps = 1.0;           ///< Speed cap [m/s].
  double a_long_max_mps2 = 1.0;     ///< |dv/dt| cap [m/s^2].
  double jerk_max_mps3 = 2.0;       ///< |d2v/dt2| cap [m/s^3].
  double a_lat_max_mps2 = 0.8;      ///< Cap on v^2 |kappa| [m/s^2].
  double cell_m = 0.05;             ///< Length over which the curvature cap is taken as one [m].
  double speed_quantum_mps = 0.05;  ///< Plateau speeds are multiples of this [m/s]; 0 = exact.
  /// Cap on the yaw rate |kappa v| [rad/s]; infinite: none (a deployed scenario defaults it
  /// to the runtime's safety.yaw_rate_limit_radps).
  double w_max_radps = std::numeric_limits<double>::infinity();
  /// Cap on |dw/dt| = |kappa_s v^2 + kappa a| [rad/s^2]; infinite: none (deployed: the
  /// runtime's safety.yaw_accel_limit_radps2). Where it binds, the plan also lowers the
  /// longitudinal acceleration on the whole path to at most w_dot_max / (2 max |kappa|).
  double w_dot_max_radps2 = std::numeric_limits<double>::infinity();
};

/// Drives P along a BezierPath from rest to rest. At time t the profile gives the arc length
/// s, speed v, acceleration and jerk; the path gives the heading th and curvature kappa(s),
/// and the reference is
///   w = kappa v,  w_dot = kappa_s v^2 + kappa a,  w_ddot = kappa_ss v^3 + 3 kappa_s v a + kappa j.
/// Speed stays below v_max and sqrt(a_lat_max / |kappa|) on every cell of cell_m, |a| below
/// a_long_max and |j| below jerk_max. The reference is for P; C lies d ahead (see
/// centre_of_mass_point()). To draw the path for C, build it from axle_waypoints_from_com().
class PathTrajectory final : public ReferenceTrajectory {
 public:
  /// Plans the speed profile along path. Errors: a non-positive or non-finite limit
  /// (segment -1), a curvature cap below 1 mm/s (the segment holding it).
  static TrajectoryResult<PathTrajectory> plan(BezierPath path, const SpeedLimits& limits);

  /// A straight run of distance_m (> 0, forwards) from start_pose (x [m], y [m], th [rad]).
  static TrajectoryResult<PathTrajectory> straight(const Eigen::Vector3d& start_pose,
                                                   double distance_m, const SpeedLimits& limits);

  /// Reference of P at t_s [s]; at rest at the start before 0 and at the end after
  /// duration_s(). Never allocates.
  Reference at(double t_s) const noexcept override;
  /// Time to the stop at the end of the path [s].
  double duration_s() const noexcept override { return profile_.duration_s(); }

  /// Profile sample (q = s [m], v [m/s], a [m/s^2], jerk [m/s^3]) and geometry at t_s.
  struct State {
    ProfileSample profile;
    PathPoint point;
  };
  /// Both at t_s [s]. Never allocates.
  State state_at(double t_s) const noexcept;

  const BezierPath& path() const noexcept { return path_; }
  const SpeedProfile& profile() const noexcept { return profile_; }
  const SpeedLimits& limits() const noexcept { return limits_; }

 private:
  // plan() with the yaw caps scaled by yaw_margin (<= 1)
  static TrajectoryResult<PathTrajectory> plan_within(BezierPath path, const SpeedLimits& limits,
                                                      double yaw_margin);

  PathTrajectory(BezierPath path, SpeedProfile profile, const SpeedLimits& limits)
      : path_(std::move(path)), profile_(std::move(profile)), limits_(limits) {}

  BezierPath path_;
  SpeedProfile profile_;
  SpeedLimits limits_;
};

/// Position of the reference centre of mass C = P + d (cos th, sin th) [m] for the
/// reference r of P and the distance d_m [m] of C ahead of P.
inline Eigen::Vector2d centre_of_mass_point(const Reference& r, double d_m) noexcept {
  return r.pose.head<2>() + d_m * Eigen::Vector2d(std::cos(r.pose.z()), std::sin(r.pose.z()));
}

}  // namespace wheeltwin::control
