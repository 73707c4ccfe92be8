// Reduced dynamics of the platform without wheel slip (the dissertation, ch. 3.2,
// eq. 3.13): Mbar eta' + Vbar(eta) eta = Bbar tau, eta = [v, w], tau = [tau_r, tau_l].
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control::models {

/// The no-slip model of one platform. Constant after construction; every call is
/// allocation-free.
class NoSlipModel {
 public:
  /// Builds the constant matrices from the platform parameters (all positive, see
  /// PlatformParams).
  explicit NoSlipModel(const PlatformParams& platform);
  /// An unconfigured model (all matrices zero), to be assigned before use.
  NoSlipModel() noexcept;

  /// Inertia matrix diag(m + 2 I_w/r^2, I + (m - 4 m_w) d^2 + 2 (R/r)^2 I_w), 2x2
  /// [kg, kg m^2].
  const Eigen::Matrix2d& Mbar() const noexcept { return M_; }
  /// Coriolis matrix for eta = [v, w]: [[0, -(m - 2 m_w) d w], [(m - 2 m_w) d w, 0]], 2x2.
  Eigen::Matrix2d Vbar(const Eigen::Vector2d& eta) const noexcept;
  /// Input matrix (1/r) [[1, 1], [R, -R]], 2x2 [1/m, -].
  const Eigen::Matrix2d& Bbar() const noexcept { return B_; }
  /// Inverse of Bbar, 2x2.
  const Eigen::Matrix2d& Bbar_inverse() const noexcept { return B_inv_; }
  /// eta' = Mbar^-1 (Bbar tau - Vbar eta) [m/s^2, rad/s^2] for body speeds eta [m/s, rad/s]
  /// and wheel torques tau [N m].
  Eigen::Vector2d eta_dot(const Eigen::Vector2d& eta, const Eigen::Vector2d& tau_Nm) const noexcept;
  /// The torques that give body acceleration eta_dot at speeds eta (computed torque):
  /// Bbar^-1 (Mbar eta_dot + Vbar eta) [N m].
  Eigen::Vector2d torque_for(const Eigen::Vector2d& eta,
                             const Eigen::Vector2d& eta_dot) const noexcept;
  /// Kinetic energy of the platform and its spinning wheels, eta' Mbar eta / 2 [J].
  double kinetic_energy(const Eigen::Vector2d& eta) const noexcept;
  const PlatformParams& platform() const noexcept { return p_; }

 private:
  PlatformParams p_{};
  Eigen::Matrix2d M_ = Eigen::Matrix2d::Zero(), B_ = Eigen::Matrix2d::Zero(),
                  B_inv_ = Eigen::Matrix2d::Zero();
  double md_ = 0.0;  // (m - 2 m_w) d [kg m]
};

}  // namespace wheeltwin::control::models
