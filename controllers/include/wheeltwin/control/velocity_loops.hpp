// Master-slave velocity control (the gyroscopic-platform paper): a fast inner PI loop on
// each wheel's speed rejects drivetrain friction; a slower gain-scheduled outer PI loop on
// the tracking error sets the wheel-speed references and rejects disturbances; both loops
// have anti-windup on actuator saturation.
#pragma once

#include <array>
#include <optional>

#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/control/wheel_speed_pi.hpp"

namespace wheeltwin::control {

/// The outer (master) loop, gain-scheduled on the reference speeds (De Luca, Oriolo and
/// Samson 1998, the linearised-error design): with a = max(sqrt(w_r^2 + b v_r^2), a_min),
///   v_c = v_r cos e_th + k1 e_x + ki_x int(e_x),           k1 = 2 zeta a,
///   w_c = w_r + v_r (b sinc(e_th) e_y + ki_y int(e_y)) + k3 e_th,  k3 = 2 zeta a,
/// so the linearised error dynamics keep damping zeta at every speed. The integrals act on
/// e_x and e_y, so that the only equilibrium on a circle is zero error (an integral on e_th
/// would leave a family of equilibria with a lateral offset). The integrators stop
/// while the inner loop saturates (conditional integration). Wheel-speed references
/// (v_c +- R w_c)/r feed the inner loop, with a no-slip inertia feedforward of the
/// commanded acceleration. With gain inner_loop = 0 the same outer law drives the torque
/// through a body-speed proportional map instead, tau = Bbar^-1 Mbar k_eta (alpha - eta) +
/// feedforward (the comparison without the slave loop).
class VelocityLoopsLaw final : public TrackingLaw {
 public:
  static constexpr const char* kName = "velocity_loops";
  static const std::array<GainSpec, 9> kGains;

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  void reset() noexcept override;
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;
  void on_applied(const Eigen::Vector2d& applied_Nm) noexcept override;
  double lyapunov() const noexcept override { return lyapunov_; }

  /// Commanded body speeds [v_c, w_c] of the last compute() [m/s, rad/s].
  const Eigen::Vector2d& alpha() const noexcept { return alpha_; }

 private:
  PlatformParams p_{};
  std::optional<models::NoSlipModel> model_;
  WheelSpeedPi inner_;
  double zeta_ = 0, b_ = 0, a_min_ = 0, ki_x_ = 0, ki_y_ = 0, k_eta_ = 0;
  bool use_inner_ = true;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();  // int(e_x), int(e_y) [m s]
  Eigen::Vector2d alpha_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_alpha_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_error_ = Eigen::Vector2d::Zero();  // e_x, e_y of the last compute [m]
  Eigen::Vector2d wanted_Nm_ = Eigen::Vector2d::Zero();
  bool have_last_alpha_ = false;
  double dt_s_ = 0.0;
  double lyapunov_ = 0.0;
};

}  // namespace wheeltwin::control
