// Time-indexed references for the axle midpoint P_r of a reference chair. Every
// trajectory is built once at set-up and evaluated without allocation.
#pragma once

#include <limits>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// A reference trajectory: pose of P_r, speeds and their first two derivatives at time t.
class ReferenceTrajectory {
 public:
  virtual ~ReferenceTrajectory() = default;
  /// The reference at t_s [s] (t_s >= 0). Never allocates, never throws.
  virtual Reference at(double t_s) const noexcept = 0;
  /// Time after which the reference rests for good [s]; infinity for endless references.
  virtual double duration_s() const noexcept { return std::numeric_limits<double>::infinity(); }
};

/// Constant body speeds from a start pose: a straight line (w = 0), a circle, or a turn on
/// the spot (v = 0).
class ConstantSpeedTrajectory final : public ReferenceTrajectory {
 public:
  /// start_pose: x [m], y [m], th [rad] of P_r at t = 0; v [m/s]; w [rad/s].
  ConstantSpeedTrajectory(const Eigen::Vector3d& start_pose, double v_mps, double w_radps);
  Reference at(double t_s) const noexcept override;

 private:
  Eigen::Vector3d start_;
  double v_, w_;
};

/// x = x0 + A sin(a t + p), y = y0 + B sin(b t + q), driven forwards along the curve with
/// the heading on its tangent (the form of the dissertation's T4.1 and T4.2).
class LissajousTrajectory final : public ReferenceTrajectory {
 public:
  struct Params {
    double x0_m = 0.0, y0_m = 0.0;                 ///< Centre [m].
    double A_m = 0.0, a_radps = 0.0, p_rad = 0.0;  ///< x amplitude, angular rate, phase.
    double B_m = 0.0, b_radps = 0.0, q_rad = 0.0;  ///< y amplitude, angular rate, phase.
  };
  explicit LissajousTrajectory(const Params& params) : p_(params) {}
  Reference at(double t_s) const noexcept override;

  /// A circle of radius_m about (cx, cy), starting at polar angle phase_rad, at speed v_mps
  /// (counter-clockwise for v > 0... clockwise when ccw is false).
  static Params circle(double cx_m, double cy_m, double radius_m, double v_mps, double phase_rad,
                       bool ccw);

 private:
  Params p_;
};

/// Holds a pose: zero speeds (point stabilisation, T5.2).
class HoldPoseTrajectory final : public ReferenceTrajectory {
 public:
  explicit HoldPoseTrajectory(const Eigen::Vector3d& pose) : pose_(pose) {}
  Reference at(double t_s) const noexcept override;

 private:
  Eigen::Vector3d pose_;
};

}  // namespace wheeltwin::control
