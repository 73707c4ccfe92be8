#include "wheeltwin/control/backstepping.hpp"

#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::control {

KinematicStep kinematic_step(const KinematicGains& g, const Eigen::Vector3d& pose_P,
                             const Eigen::Vector2d& eta, const Reference& ref) noexcept {
  KinematicStep k;
  k.e = tracking_error(pose_P, ref.pose);
  const double ex = k.e.x(), ey = k.e.y(), c = std::cos(k.e.z()), s = std::sin(k.e.z());
  const double v = eta.x(), w = eta.y();
  const double v_r = ref.eta.x(), w_r = ref.eta.y();
  const double v_r_dot = ref.eta_dot.x(), w_r_dot = ref.eta_dot.y();

  // error dynamics of P
  k.e_dot = {w * ey - v + v_r * c, -w * ex + v_r * s};
  const double eth_dot = w_r - w;

  // virtual speeds and their analytic derivative
  k.alpha = {v_r * c + g.k_x * ex, w_r + v_r * (g.k_y * ey + g.k_th * s)};
  k.alpha_dot = {v_r_dot * c - v_r * s * eth_dot + g.k_x * k.e_dot.x(),
                 w_r_dot + v_r_dot * (g.k_y * ey + g.k_th * s) +
                     v_r * (g.k_y * k.e_dot.y() + g.k_th * c * eth_dot)};
  k.z = eta - k.alpha;
  k.cross = {ex, s / g.k_y};
  k.V1 = 0.5 * (ex * ex + ey * ey) + (1.0 - c) / g.k_y;
  return k;
}

Status BacksteppingLaw::configure_common(const PlatformParams& platform,
                                         std::span<const GainSpec> specs, const GainSet& gains,
                                         std::span<double> values) {
  if (!read_gains(specs, gains, values)) return Status::kInvalidParameter;
  kin_ = {values[0], values[1], values[2]};
  k_ = {values[3], values[4]};
  model_ = models::NoSlipModel(platform);
  reset();
  return Status::kOk;
}

Status BacksteppingLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> values{};
  return configure_common(platform, kGains, gains, values);
}

void BacksteppingLaw::reset() noexcept {
  step_ = KinematicStep{};
  u_.setZero();
  lyapunov_ = 0.0;
}

Eigen::Vector2d BacksteppingLaw::nominal_acceleration() const noexcept {
  return step_.alpha_dot + step_.cross - k_.cwiseProduct(step_.z);
}

Status BacksteppingLaw::compute(const PlantState& state, const Reference& ref, double,
                                Eigen::Vector2d* torque_Nm) noexcept {
  // kinematic step, then computed torque for u = alpha' + beta
  step_ = kinematic_step(kin_, state.pose_P, state.eta, ref);
  u_ = nominal_acceleration();
  *torque_Nm = model_.torque_for(state.eta, u_);
  lyapunov_ = step_.V1 + 0.5 * step_.z.squaredNorm();
  return Status::kOk;
}

}  // namespace wheeltwin::control
