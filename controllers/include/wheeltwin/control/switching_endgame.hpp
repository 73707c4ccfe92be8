// Point stabilisation with a switching end-game (the gyroscopic-platform paper's
// large/short-displacement switching; the dissertation's case T5.2): a polar-coordinate pose law
// brings the chair near the goal pose, and a PID takes over inside an elliptic commutation region.
#pragma once

#include <array>
#include <optional>

#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/control/wheel_speed_pi.hpp"

namespace wheeltwin::control {

/// Drives the axle midpoint P to the reference pose (the reference speeds are ignored: this
/// is a regulator, for HoldPoseTrajectory references).
///
/// Brockett's condition: no smooth time-invariant state feedback stabilises a pose of a
/// nonholonomic platform, so a tracking law with v_r = w_r = 0 (Kanayama, backstepping)
/// stalls with a lateral offset or oscillates in heading. This law escapes the condition in
/// two ways: the large-displacement stage is smooth only away from the goal (polar
/// coordinates are singular at it), and the end-game is switched in.
///
/// Large displacement (Aicardi, Casalino, Bicchi and Balestrino 1995): with e the distance
/// from P to the goal, alpha the angle from the heading to the goal direction and theta the
/// angle from the goal heading to the goal direction,
///   v = gamma cos(alpha) e,   w = k alpha + gamma cos(alpha) sin(alpha)/alpha (alpha + h theta),
/// for which V = (e^2 + alpha^2 + h theta^2)/2 has V' = -gamma cos^2(alpha) e^2 - k alpha^2.
/// Both speeds are scaled by one common factor so that |v| <= v_max and |w| <= w_max (a time
/// scaling: the path and the sign of V' are kept, and the wheels stay within the traction of
/// a slippery road). The commanded speeds are held by the wheel-speed PI servos (WheelSpeedPi) with
/// a no-slip inertia feedforward.
///
/// Commutation: the end-game starts when e^2/e_lim^2 + v^2/v_lim^2 <= 1 (v the measured body
/// speed) and ends, with hysteresis, only when that sum exceeds exit_factor^2.
///
/// Short displacement: a PID on the body-frame errors gives the force and the yaw moment,
///   F = kp_x e_x + ki_x int(e_x) - kd_x v,   M = kp_th e_th + ki_th int(e_th) - kd_th w,
/// tau = Bbar^-1 [F, M]; the integrals overcome static and drivetrain friction (the limit
/// cycle of a PD is about (F_s - F_c)/(2 kp)). Integration stops while the torque is limited.
class SwitchingEndgameLaw final : public TrackingLaw {
 public:
  static constexpr const char* kName = "switching_endgame";
  static const std::array<GainSpec, 16> kGains;

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  void reset() noexcept override;
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;
  void on_applied(const Eigen::Vector2d& applied_Nm) noexcept override;
  double lyapunov() const noexcept override { return lyapunov_; }

  /// True while the short-displacement PID is active.
  bool in_endgame() const noexcept { return endgame_; }
  /// Number of switches into the end-game since reset().
  int endgame_entries() const noexcept { return entries_; }

 private:
  Eigen::Vector2d large_displacement(const PlantState& state, const Eigen::Vector3d& goal,
                                     double dt_s) noexcept;
  Eigen::Vector2d short_displacement(const PlantState& state, const Eigen::Vector3d& goal,
                                     double dt_s) noexcept;

  PlatformParams p_{};
  std::optional<models::NoSlipModel> model_;
  WheelSpeedPi servo_;
  double gamma_ = 0, k_alpha_ = 0, h_ = 0, v_max_ = 0, w_max_ = 0;
  double e_lim_ = 0, v_lim_ = 0, exit_factor_ = 0;
  double kp_x_ = 0, ki_x_ = 0, kd_x_ = 0, kp_th_ = 0, ki_th_ = 0, kd_th_ = 0;
  bool endgame_ = false;
  int entries_ = 0;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();    // int(e_x) [m s], int(e_th) [rad s]
  Eigen::Vector2d last_error_ = Eigen::Vector2d::Zero();  // e_x [m], e_th [rad]
  Eigen::Vector2d wanted_Nm_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_cmd_ = Eigen::Vector2d::Zero();  // last commanded [v, w]
  bool have_last_cmd_ = false;
  double dt_s_ = 0.0;
  double lyapunov_ = 0.0;
};

}  // namespace wheeltwin::control
