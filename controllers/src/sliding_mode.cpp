#include "wheeltwin/control/sliding_mode.hpp"

#include <cmath>

namespace wheeltwin::control {

Status SlidingModeLaw::configure_common(const PlatformParams& platform,
                                        std::span<const GainSpec> specs, const GainSet& gains,
                                        std::span<double> v) {
  if (!read_gains(specs, gains, v)) return Status::kInvalidParameter;
  body_.configure(platform, tyre_from_gains(v, 8), {v[0], v[1], v[2]}, {v[3], v[4]}, v[6], v[7]);
  k_wheel_ = Eigen::Vector2d::Constant(v[5]);
  rho_margin_ = v[14];
  phi_ = v[15];
  rho_.setZero();
  return Status::kOk;
}

Status SlidingModeLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> v{};
  return configure_common(platform, kGains, gains, v);
}

Status SlidingModeLaw::compute_with(const RobustBoundGains* robust, const PlantState& state,
                                    const Reference& ref, double dt_s,
                                    Eigen::Vector2d* torque_Nm) noexcept {
  const Status st = body_.update(state, ref, dt_s, robust);
  if (st != Status::kOk) return st;

  // switching gain: dominate the cross term M3' z1 (of the true M3 for the robust law)
  if (robust) {
    const double eps = robust->uncertainty / (1.0 - robust->uncertainty);
    const Eigen::Vector2d bound =
        body_.model().M3().cwiseAbs().transpose() * body_.kinematic().z.cwiseAbs();
    rho_ = (1.0 + eps) * bound + Eigen::Vector2d::Constant(rho_margin_);
  } else {
    rho_ = body_.coupling().cwiseAbs() + Eigen::Vector2d::Constant(rho_margin_);
  }

  // wheels: sliding surface s = z2 with a boundary layer
  const Eigen::Vector2d& s = body_.z2();
  const Eigen::Vector2d switching = -robust_term(s, rho_, phi_);
  const models::SlipModel& m = body_.model();
  const Eigen::Vector2d wheel_acc =
      -body_.wheel_rest_radps2() + body_.w_d_dot() - switching - k_wheel_.cwiseProduct(s);
  *torque_Nm = m.platform().I_w_kgm2 * wheel_acc - body_.wheel_disturbance_Nm();
  torque_Nm_ = *torque_Nm;
  return Status::kOk;
}

void SlidingModeLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  body_.on_applied(applied_Nm, torque_Nm_, k_wheel_);
}

Status SlidingModeLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                               Eigen::Vector2d* torque_Nm) noexcept {
  return compute_with(nullptr, state, ref, dt_s, torque_Nm);
}

Status SlidingModeRobustLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> v{};
  const Status s = configure_common(platform, kGains, gains, v);
  robust_ = {v[16], v[17], v[18]};
  return s;
}

Status SlidingModeRobustLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                                     Eigen::Vector2d* torque_Nm) noexcept {
  return compute_with(&robust_, state, ref, dt_s, torque_Nm);
}

}  // namespace wheeltwin::control
