// The wheel-speed PI servo of each drive wheel, with back-calculation anti-windup: the inner
// loop of the velocity loops, and the servos of the kanayama law and the switching end-game.
#pragma once

#include <Eigen/Core>

namespace wheeltwin::control {

/// The inner (slave) loop: one PI per wheel, tau = ff + kp e + ki int(e), e = w_ref - w,
/// with back-calculation anti-windup: after the loop learns the applied (limited) torque,
/// the integrator is set so that the PI output equals it. Allocation-free.
class WheelSpeedPi {
 public:
  /// kp [N m s/rad], ki [N m/rad], both >= 0.
  void set_gains(double kp, double ki) noexcept {
    kp_ = kp;
    ki_ = ki;
  }
  void reset() noexcept;
  /// Torques [N m] for speed references w_ref and measured speeds w [rad/s] over dt_s [s],
  /// plus the feedforward torque ff_Nm [N m].
  Eigen::Vector2d compute(const Eigen::Vector2d& w_ref_radps, const Eigen::Vector2d& w_radps,
                          const Eigen::Vector2d& ff_Nm, double dt_s) noexcept;
  /// Anti-windup with the torque actually applied [N m]; returns true if it differed.
  bool on_applied(const Eigen::Vector2d& applied_Nm) noexcept;

 private:
  double kp_ = 0.0, ki_ = 0.0;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();  // [rad]
  Eigen::Vector2d error_ = Eigen::Vector2d::Zero();     // [rad/s]
  Eigen::Vector2d ff_ = Eigen::Vector2d::Zero();        // [N m]
};

}  // namespace wheeltwin::control
