// Jerk-limited rest-to-rest speed profiles along one coordinate (arc length of a path, or the
// heading of a turn on the spot): accelerate, cruise, decelerate (dissertation ch. 7.4), with
// a piecewise speed cap such as the curvature's lateral-acceleration limit.
#pragma once

#include <cstddef>
#include <vector>

#include "wheeltwin/control/trajectory/trajectory_error.hpp"

namespace wheeltwin::control {

/// Limits of a motion along one coordinate q (metres for a path, radians for a turn).
struct MotionLimits {
  double v_max = 1.0;  ///< Largest |dq/dt| [q/s].
  double a_max = 1.0;  ///< Largest |d2q/dt2| [q/s^2].
  double j_max = 2.0;  ///< Largest |d3q/dt3| [q/s^3].
};

/// The profile at one instant.
struct ProfileSample {
  double q = 0.0;     ///< Coordinate travelled since the start [q].
  double v = 0.0;     ///< Rate dq/dt [q/s].
  double a = 0.0;     ///< d2q/dt2 [q/s^2].
  double jerk = 0.0;  ///< d3q/dt3 [q/s^3], piecewise constant.
};

/// A rest-to-rest profile made of plateaus joined by symmetric S-curves (jerk +-j_max, then
/// constant acceleration at most a_max, then jerk -+j_max; zero acceleration at both ends).
/// Along the way the rate never exceeds the cap of the cell it is in, so every limit holds
/// by construction. Plateau levels are the cell caps rounded down to a multiple of the
/// quantum, then lowered where a plateau is too short for its S-curves.
class SpeedProfile {
 public:
  /// Plans a profile over length (> 0) whose rate stays below v_max and below cell_cap[i]
  /// on cell i (cell_cap.size() equal cells over the length; an empty vector means no cap
  /// but v_max). speed_quantum (>= 0; 0 keeps the caps) groups cells into plateaus. Errors:
  /// a non-finite or non-positive limit, length or cap (segment -1).
  static TrajectoryResult<SpeedProfile> plan(double length, const std::vector<double>& cell_cap,
                                             const MotionLimits& limits, double speed_quantum);

  /// The profile at t_s [s]: at rest at 0 before the start, at rest at length after the end.
  /// Never allocates.
  ProfileSample at(double t_s) const noexcept;
  /// Time to the stop [s].
  double duration_s() const noexcept { return duration_; }
  /// Length of the motion [q].
  double length() const noexcept { return length_; }
  /// Number of phases (S-curves and plateaus); the jerk is constant inside each S-curve part.
  std::size_t phase_count() const noexcept { return phases_.size(); }
  /// Times at which the jerk may jump (starts of every constant-jerk piece) [s], sorted.
  const std::vector<double>& knot_times_s() const noexcept { return knots_; }

 private:
  struct Phase {
    double t0 = 0.0;     // start time [s]
    double q0 = 0.0;     // coordinate at the start
    double v0 = 0.0;     // rate at the start
    double T = 0.0;      // duration [s]
    double sigma = 0.0;  // +1 speeding up, -1 slowing down, 0 plateau
    double Tj = 0.0;     // duration of each jerk piece [s]
    double Ta = 0.0;     // duration of the constant-acceleration piece [s]
    double j = 0.0;      // jerk magnitude
  };
  static ProfileSample eval(const Phase& p, double tau) noexcept;

  std::vector<Phase> phases_;
  std::vector<double> knots_;
  double duration_ = 0.0;
  double length_ = 0.0;
};

}  // namespace wheeltwin::control
