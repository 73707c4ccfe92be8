#include "wheeltwin/control/models/single_wheel_model.hpp"

namespace wheeltwin::control::models {

double SingleWheelModel::friction_force(const State& x) const noexcept {
  return p_.normal_load_N * lugre::ode_force_per_load(p_.tyre, p_.theta, x[2], slip_speed(x));
}

SingleWheelModel::State SingleWheelModel::xdot(const State& x, double tau_Nm) const noexcept {
  const double vs = slip_speed(x);
  const double F = friction_force(x);
  return {(tau_Nm - p_.r_m * F) / p_.J_kgm2, F / p_.M_kg,
          lugre::z_dot(p_.tyre, p_.theta, x[2], vs)};
}

SingleWheelModel::State SingleWheelModel::rk4_step(const State& x, double tau_Nm,
                                                   double dt_s) const noexcept {
  const State k1 = xdot(x, tau_Nm);
  const State k2 = xdot(x + 0.5 * dt_s * k1, tau_Nm);
  const State k3 = xdot(x + 0.5 * dt_s * k2, tau_Nm);
  const State k4 = xdot(x + dt_s * k3, tau_Nm);
  return x + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace wheeltwin::control::models
