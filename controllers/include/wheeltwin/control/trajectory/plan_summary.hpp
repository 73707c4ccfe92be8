// Sampling a reference into table rows and peak values, for `wheeltwin plan` to write out.
#pragma once

#include <cstddef>
#include <vector>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/trajectory/trajectory_error.hpp"

namespace wheeltwin::control {

/// One sample of a planned reference (of P).
struct PlanRow {
  double t_s = 0.0;            ///< Time [s].
  double s_m = 0.0;            ///< Distance driven, integral of |v| (trapezoid) [m].
  double x_m = 0.0;            ///< x of P [m].
  double y_m = 0.0;            ///< y of P [m].
  double heading_rad = 0.0;    ///< Heading [rad], continuous.
  double v_mps = 0.0;          ///< Speed [m/s].
  double w_radps = 0.0;        ///< Yaw rate [rad/s].
  double curvature_1pm = 0.0;  ///< w / v, 0 where |v| < 1e-9 m/s [1/m].
  double a_long_mps2 = 0.0;    ///< dv/dt [m/s^2].
  double a_lat_mps2 = 0.0;     ///< v w [m/s^2].
  double jerk_mps3 = 0.0;      ///< d2v/dt2 [m/s^3].
};

/// Peaks over the sampled rows (absolute values).
struct PlanSummary {
  double length_m = 0.0;             ///< Distance driven [m].
  double duration_s = 0.0;           ///< Sampled horizon [s].
  double peak_speed_mps = 0.0;       ///< max |v| [m/s].
  double peak_yaw_rate_radps = 0.0;  ///< max |w| [rad/s].
  double peak_a_long_mps2 = 0.0;     ///< max |dv/dt| [m/s^2].
  double peak_a_lat_mps2 = 0.0;      ///< max |v w| [m/s^2].
  double peak_jerk_mps3 = 0.0;       ///< max |d2v/dt2| [m/s^3].
  std::size_t row_count = 0;         ///< Number of samples.
};

/// Samples traj at t = 0, dt_s, 2 dt_s, ... and at the end of the horizon, which is
/// traj.duration_s() when horizon_s is 0, else horizon_s [s]. When rows is not null it is
/// cleared and filled. Errors (segment -1): dt_s not > 0, a horizon that is not finite and
/// positive (an endless reference without horizon_s).
TrajectoryResult<PlanSummary> summarise_plan(const ReferenceTrajectory& traj, double dt_s,
                                             std::vector<PlanRow>* rows = nullptr,
                                             double horizon_s = 0.0);

}  // namespace wheeltwin::control
