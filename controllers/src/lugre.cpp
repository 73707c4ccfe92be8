#include "wheeltwin/control/lugre.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::control::lugre {
namespace {

// bristle relaxation rate a = theta sigma0 |v| / h(v) [1/s]
double relaxation_rate(const Params& p, double theta, double v_mps) noexcept {
  return theta * p.sigma0_per_m * std::abs(v_mps) / g(p, v_mps);
}

}  // namespace

double g(const Params& p, double v_mps) noexcept {
  const double h = p.mu_c + (p.mu_s - p.mu_c) * std::exp(-std::abs(v_mps / p.v_s_mps));
  return std::max(h, kMinG);
}

double steady_force_per_load(const Params& p, double theta, double v_mps) noexcept {
  const double sgn = v_mps > 0.0 ? 1.0 : (v_mps < 0.0 ? -1.0 : 0.0);
  return g(p, v_mps) / theta * sgn + p.sigma2_s_per_m * v_mps;
}

double lambda(const Params& p, double theta, double z_m, double v_mps) noexcept {
  return relaxation_rate(p, theta, v_mps) * z_m;
}

double z_dot(const Params& p, double theta, double z_m, double v_mps) noexcept {
  return v_mps - lambda(p, theta, z_m, v_mps);
}

double advance_z(const Params& p, double theta, double z_m, double v_slip_mps,
                 double dt_s) noexcept {
  // bristle update: exact for frozen slip speed, z(dt) = z e^(-a dt) + v (1 - e^(-a dt)) / a
  const double a = relaxation_rate(p, theta, v_slip_mps);
  const double decay = std::exp(-a * dt_s);
  const double gain = a * dt_s > 1e-12 ? -std::expm1(-a * dt_s) / a : dt_s;
  return z_m * decay + v_slip_mps * gain;
}

double force_per_load(const Params& p, double z_m, double z_dot_mps, double v_mps) noexcept {
  return p.sigma0_per_m * z_m + p.sigma1_s_per_m * z_dot_mps + p.sigma2_s_per_m * v_mps;
}

double ode_force_per_load(const Params& p, double theta, double z_m, double v_mps) noexcept {
  return force_per_load(p, z_m, z_dot(p, theta, z_m, v_mps), v_mps);
}

}  // namespace wheeltwin::control::lugre
