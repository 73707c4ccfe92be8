#include "wheeltwin/control/backstepping_robust.hpp"

#include <cmath>

namespace wheeltwin::control {

Eigen::Vector2d robust_bound(const RobustBoundGains& g, const Eigen::Vector2d& u,
                             const Eigen::Vector2d& eta, const Eigen::Vector2d& M_diag,
                             double md) noexcept {
  const double eps = g.uncertainty / (1.0 - g.uncertainty);
  const double v = eta.x(), w = eta.y();
  const Eigen::Vector2d coriolis(w * w, std::abs(w * v));
  Eigen::Vector2d rho;
  for (int i = 0; i < 2; ++i) {
    const double h =
        g.uncertainty * std::abs(md) * coriolis[i] / ((1.0 - g.uncertainty) * M_diag[i]);
    rho[i] = (eps * std::abs(u[i]) + h) / (1.0 - eps) + g.margin;
  }
  return rho;
}

Eigen::Vector2d robust_term(const Eigen::Vector2d& z, const Eigen::Vector2d& rho,
                            double phi) noexcept {
  Eigen::Vector2d a;
  for (int i = 0; i < 2; ++i) {
    const double s = phi > 0.0 ? sat(z[i] / phi) : (z[i] > 0.0 ? 1.0 : (z[i] < 0.0 ? -1.0 : 0.0));
    a[i] = -rho[i] * s;
  }
  return a;
}

Status BacksteppingRobustLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> values{};
  const Status s = configure_common(platform, kGains, gains, values);
  robust_ = {values[5], values[6], values[7]};
  a_.setZero();
  return s;
}

Status BacksteppingRobustLaw::compute(const PlantState& state, const Reference& ref, double,
                                      Eigen::Vector2d* torque_Nm) noexcept {
  // nominal backstepping acceleration, then the robust term against the mass mismatch
  step_ = kinematic_step(kin_, state.pose_P, state.eta, ref);
  const Eigen::Vector2d u_bs = nominal_acceleration();
  const PlatformParams& p = model_.platform();
  const double md = (p.m_kg - 2.0 * p.m_w_kg) * p.d_m;
  const Eigen::Vector2d rho = robust_bound(robust_, u_bs, state.eta, model_.Mbar().diagonal(), md);
  a_ = robust_term(step_.z, rho, robust_.phi);
  u_ = u_bs + a_;
  *torque_Nm = model_.torque_for(state.eta, u_);
  lyapunov_ = step_.V1 + 0.5 * step_.z.squaredNorm();
  return Status::kOk;
}

}  // namespace wheeltwin::control
