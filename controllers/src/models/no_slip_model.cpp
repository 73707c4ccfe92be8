#include "wheeltwin/control/models/no_slip_model.hpp"

#include <Eigen/LU>

namespace wheeltwin::control::models {

NoSlipModel::NoSlipModel() noexcept = default;

NoSlipModel::NoSlipModel(const PlatformParams& platform) : p_(platform) {
  const double ratio = p_.R_m / p_.r_m;
  M_.setZero();
  M_(0, 0) = p_.m_kg + 2.0 * p_.I_w_kgm2 / (p_.r_m * p_.r_m);
  M_(1, 1) =
      p_.I_kgm2 + (p_.m_kg - 4.0 * p_.m_w_kg) * p_.d_m * p_.d_m + 2.0 * ratio * ratio * p_.I_w_kgm2;
  B_ << 1.0, 1.0, p_.R_m, -p_.R_m;
  B_ /= p_.r_m;
  B_inv_ = B_.inverse();
  md_ = (p_.m_kg - 2.0 * p_.m_w_kg) * p_.d_m;
}

Eigen::Matrix2d NoSlipModel::Vbar(const Eigen::Vector2d& eta) const noexcept {
  Eigen::Matrix2d V;
  V << 0.0, -md_ * eta.y(), md_ * eta.y(), 0.0;
  return V;
}

Eigen::Vector2d NoSlipModel::eta_dot(const Eigen::Vector2d& eta,
                                     const Eigen::Vector2d& tau_Nm) const noexcept {
  const Eigen::Vector2d rhs = B_ * tau_Nm - Vbar(eta) * eta;
  return {rhs.x() / M_(0, 0), rhs.y() / M_(1, 1)};
}

Eigen::Vector2d NoSlipModel::torque_for(const Eigen::Vector2d& eta,
                                        const Eigen::Vector2d& eta_dot) const noexcept {
  return B_inv_ * (M_ * eta_dot + Vbar(eta) * eta);
}

double NoSlipModel::kinetic_energy(const Eigen::Vector2d& eta) const noexcept {
  return 0.5 * eta.dot(M_ * eta);
}

}  // namespace wheeltwin::control::models
