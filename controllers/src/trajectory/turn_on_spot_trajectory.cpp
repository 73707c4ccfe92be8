#include "wheeltwin/control/trajectory/turn_on_spot_trajectory.hpp"

#include <cmath>
#include <utility>

namespace wheeltwin::control {

TrajectoryResult<TurnOnSpotTrajectory> TurnOnSpotTrajectory::plan(const Eigen::Vector3d& start_pose,
                                                                  double angle_rad,
                                                                  const MotionLimits& limits) {
  if (!std::isfinite(angle_rad) || angle_rad == 0.0)
    return TrajectoryError{-1, "turn angle must be finite and non-zero"};
  auto prof = SpeedProfile::plan(std::abs(angle_rad), {}, limits, 0.0);
  if (!prof.ok()) return TrajectoryError{-1, "turn: " + prof.error().rule};
  return TurnOnSpotTrajectory(start_pose, angle_rad > 0.0 ? 1.0 : -1.0, std::move(prof).value());
}

Reference TurnOnSpotTrajectory::at(double t_s) const noexcept {
  // the profile drives the heading; the axle midpoint stays put
  const ProfileSample p = profile_.at(t_s);
  Reference r;
  r.pose = {start_.x(), start_.y(), start_.z() + sign_ * p.q};
  r.eta = {0.0, sign_ * p.v};
  r.eta_dot = {0.0, sign_ * p.a};
  r.eta_ddot = {0.0, sign_ * p.jerk};
  return r;
}

}  // namespace wheeltwin::control
