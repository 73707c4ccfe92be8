#include "wheeltwin/control/friction_observer.hpp"

#include <cmath>

namespace wheeltwin::control {

Status FrictionObserver::configure(const FrictionObserverConfig& config) noexcept {
  const PlatformParams& p = config.platform;
  const bool ok = std::isfinite(p.r_m) && p.r_m > 0.0 && std::isfinite(p.R_m) && p.R_m > 0.0 &&
                  std::isfinite(p.I_w_kgm2) && p.I_w_kgm2 > 0.0 &&
                  std::isfinite(config.bandwidth_radps) && config.bandwidth_radps >= 0.0 &&
                  std::isfinite(config.damping) && config.damping > 0.0 &&
                  config.tyre.sigma0_per_m > 0.0;
  if (!ok) return Status::kInvalidParameter;
  cfg_ = config;
  reset(Eigen::Vector2d::Zero());
  return Status::kOk;
}

void FrictionObserver::reset(const Eigen::Vector2d& wheel_speed_radps,
                             const Eigen::Vector2d& z0_m) noexcept {
  z_ = z0_m;
  w_hat_ = wheel_speed_radps;
  v_s_.setZero();
  force_.setZero();
  e_.setZero();
}

void FrictionObserver::update(const Eigen::Vector2d& applied_torque_Nm,
                              const Eigen::Vector2d& wheel_speed_radps, const Eigen::Vector2d& eta,
                              const Eigen::Vector2d& normal_load_N, const Eigen::Vector2d& theta,
                              double dt_s) noexcept {
  const PlatformParams& p = cfg_.platform;
  const lugre::Params& t = cfg_.tyre;
  const double L = 2.0 * cfg_.damping * cfg_.bandwidth_radps;
  const double w2 = cfg_.bandwidth_radps * cfg_.bandwidth_radps;
  const double side[2] = {1.0, -1.0};
  for (int i = 0; i < 2; ++i) {
    // wheel-speed predictor over the period, with the force of the period's start
    e_[i] = wheel_speed_radps[i] - w_hat_[i];
    w_hat_[i] += dt_s * ((applied_torque_Nm[i] - p.r_m * force_[i]) / p.I_w_kgm2 + L * e_[i]);
    e_[i] = wheel_speed_radps[i] - w_hat_[i];

    // bristle: exact model step at the new slip speed, then the injection
    const double v_s = p.r_m * wheel_speed_radps[i] - eta.x() - side[i] * p.R_m * eta.y();
    const double a = theta[i] * t.sigma0_per_m * std::abs(v_s) / lugre::g(t, v_s);
    const double stiffness = t.sigma0_per_m - t.sigma1_s_per_m * a;  // dF/dz per unit load
    const double c_nominal = p.r_m / p.I_w_kgm2 * normal_load_N[i] * t.sigma0_per_m;
    const double k = c_nominal > 0.0 ? w2 * stiffness / (c_nominal * t.sigma0_per_m) : 0.0;
    z_[i] = lugre::advance_z(t, theta[i], z_[i], v_s, dt_s) - dt_s * k * e_[i];

    // force estimate for the next prediction
    force_[i] =
        normal_load_N[i] * (stiffness * z_[i] + (t.sigma1_s_per_m + t.sigma2_s_per_m) * v_s);
    v_s_[i] = v_s;
  }
}

}  // namespace wheeltwin::control
