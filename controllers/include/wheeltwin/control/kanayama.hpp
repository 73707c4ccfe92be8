// Kinematic tracking law of Kanayama et al. (1990), dissertation eq. 4.3, feeding one
// speed PI servo per wheel with anti-windup (the wheel-speed servo of the over-actuated-vehicle
// thesis).
#pragma once

#include <array>

#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/control/wheel_speed_pi.hpp"

namespace wheeltwin::control {

/// alpha = [v_r cos e_th + k_x e_x ; w_r + v_r (k_y e_y + k_th sin e_th)] gives the commanded
/// body speeds; each wheel's speed (alpha_1 +- R alpha_2)/r is held by a PI servo
/// (WheelSpeedPi) with the no-slip inertia feedforward Bbar^-1 Mbar alpha' (no Coriolis term).
/// When the loop clips the torque, the integrator is back-calculated so that it never winds up.
class KanayamaLaw final : public TrackingLaw {
 public:
  static constexpr const char* kName = "kanayama";
  static const std::array<GainSpec, 6> kGains;

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  void reset() noexcept override;
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;
  void on_applied(const Eigen::Vector2d& applied_Nm) noexcept override;
  double lyapunov() const noexcept override { return lyapunov_; }

  /// Commanded body speeds [v, w] of the last compute().
  const Eigen::Vector2d& alpha() const noexcept { return alpha_; }

 private:
  PlatformParams p_{};
  models::NoSlipModel model_;            // its inertia Mbar gives the feedforward
  WheelSpeedPi servo_;                   // the wheel-speed PI servos with back-calculation
  double k_x_ = 0, k_y_ = 0, k_th_ = 0;  // kinematic gains [1/s], [1/m^2], [1/m]
  double v_ff_ = 0;                      // share of the no-slip inertia feedforward [-]
  Eigen::Vector2d alpha_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_alpha_ = Eigen::Vector2d::Zero();
  bool have_last_alpha_ = false;
  double lyapunov_ = 0.0;
};

}  // namespace wheeltwin::control
