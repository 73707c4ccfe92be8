// Observer of the LuGre bristle states z_r, z_l of the drive tyres (the dissertation, ch. 3.3),
// for the slip laws on the chair, where the bristles cannot be measured.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Configuration of a FrictionObserver.
struct FrictionObserverConfig {
  PlatformParams platform{};      ///< r, R and I_w are used.
  lugre::Params tyre{};           ///< Tyre model of both drive wheels.
  double bandwidth_radps = 20.0;  ///< Observer natural frequency omega_o [rad/s], >= 0.
  double damping = 0.8;           ///< Observer damping zeta [-], > 0.
};

/// Canudas de Wit style bristle observer, one per wheel i, driven by the wheel-speed
/// prediction error e_i = w_i - w_hat_i:
///   z_hat' = v_s - theta sigma0 |v_s| / h(v_s) z_hat - k_i e,
///   I_w w_hat' = tau - r F_hat + I_w L e,
///   F_hat = F_n ((sigma0 - sigma1 a) z_hat + (sigma1 + sigma2) v_s),  a = theta sigma0 |v_s|/h,
/// with the slip speed v_s = r w_i - v -+ R w from the measured wheel speed and the body speeds
/// (encoders and the VelocityEstimator, or the oracle). For the bristle error z~ = z - z_hat
/// and e the linearised error dynamics are z~' = -a z~ + k e, e' = -c z~ - L e with
/// c = (r/I_w) F_n (sigma0 - sigma1 a); the injection k = omega_o^2 (sigma0 - sigma1 a) /
/// ((r/I_w) F_n sigma0^2) makes k c = omega_o^2 (sigma0 - sigma1 a)^2 / sigma0^2 >= 0, so the
/// characteristic polynomial s^2 + (a + L) s + a L + k c is Hurwitz for every slip speed,
/// also in sliding where sigma0 - sigma1 a changes sign; L = 2 zeta omega_o. The model part is
/// advanced exactly for a frozen slip speed (lugre::advance_z), the injection by Euler. With
/// omega_o = 0 the observer is the open-loop LuGre model. Allocation-free, never throws.
class FrictionObserver {
 public:
  /// Returns kInvalidParameter for non-positive geometry or gains out of range.
  Status configure(const FrictionObserverConfig& config) noexcept;
  /// Starts from bristle deflections z0_m [m] and the measured wheel speeds [rad/s].
  void reset(const Eigen::Vector2d& wheel_speed_radps,
             const Eigen::Vector2d& z0_m = Eigen::Vector2d::Zero()) noexcept;
  /// Advances one period dt_s [s]: applied_torque_Nm [N m] was held over the period that
  /// ends now; wheel_speed_radps [rad/s] and eta [v m/s, w rad/s] are measured now;
  /// normal_load_N [N] and theta [-] per wheel.
  void update(const Eigen::Vector2d& applied_torque_Nm, const Eigen::Vector2d& wheel_speed_radps,
              const Eigen::Vector2d& eta, const Eigen::Vector2d& normal_load_N,
              const Eigen::Vector2d& theta, double dt_s) noexcept;

  /// Estimated bristle deflections [z_r, z_l] [m].
  const Eigen::Vector2d& bristle_m() const noexcept { return z_; }
  /// Estimated friction forces [F_r, F_l] [N] at the last update.
  const Eigen::Vector2d& force_N() const noexcept { return force_; }
  /// Wheel-speed prediction error [w - w_hat] [rad/s] at the last update.
  const Eigen::Vector2d& innovation_radps() const noexcept { return e_; }

 private:
  FrictionObserverConfig cfg_{};
  Eigen::Vector2d z_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_hat_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_s_ = Eigen::Vector2d::Zero();  // slip speeds of the last update [m/s]
  Eigen::Vector2d force_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d e_ = Eigen::Vector2d::Zero();
};

}  // namespace wheeltwin::control
