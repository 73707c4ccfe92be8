#include "wheeltwin/control/lugre_patch.hpp"

#include <cmath>

namespace wheeltwin::control::lugre {

PatchParams isotropic(const Params& p) noexcept {
  PatchParams out;
  out.longitudinal = p;
  out.sigma0_lat_per_m = p.sigma0_per_m;
  out.sigma1_lat_s_per_m = p.sigma1_s_per_m;
  out.sigma2_lat_s_per_m = p.sigma2_s_per_m;
  return out;
}

Eigen::Vector2d stiffness(const PatchParams& p) noexcept {
  return {p.longitudinal.sigma0_per_m, p.sigma0_lat_per_m};
}

Eigen::Vector2d damping(const PatchParams& p) noexcept {
  return {p.longitudinal.sigma1_s_per_m, p.sigma1_lat_s_per_m};
}

Eigen::Vector2d viscous(const PatchParams& p) noexcept {
  return {p.longitudinal.sigma2_s_per_m, p.sigma2_lat_s_per_m};
}

Eigen::Vector2d relaxation_rates(const PatchParams& p, double theta,
                                 const Eigen::Vector2d& v_mps) noexcept {
  // one budget: the Stribeck curve of the slip magnitude scales both directions
  const double speed = v_mps.norm();
  return theta * speed / g(p.longitudinal, speed) * stiffness(p);
}

Eigen::Vector2d z_dot(const PatchParams& p, double theta, const Eigen::Vector2d& z_m,
                      const Eigen::Vector2d& v_mps) noexcept {
  return v_mps - relaxation_rates(p, theta, v_mps).cwiseProduct(z_m);
}

Eigen::Vector2d advance_z(const PatchParams& p, double theta, const Eigen::Vector2d& z_m,
                          const Eigen::Vector2d& v_mps, double dt_s) noexcept {
  return step(p, theta, z_m, v_mps, dt_s).z_m;
}

Eigen::Vector2d force_per_load(const PatchParams& p, const Eigen::Vector2d& z_m,
                               const Eigen::Vector2d& z_dot_mps,
                               const Eigen::Vector2d& v_mps) noexcept {
  return stiffness(p).cwiseProduct(z_m) + damping(p).cwiseProduct(z_dot_mps) +
         viscous(p).cwiseProduct(v_mps);
}

Eigen::Vector2d steady_force_per_load(const PatchParams& p, double theta,
                                      const Eigen::Vector2d& v_mps) noexcept {
  const double speed = v_mps.norm();
  const Eigen::Vector2d dir =
      speed > 0.0 ? Eigen::Vector2d(v_mps / speed) : Eigen::Vector2d::Zero();
  return g(p.longitudinal, speed) / theta * dir + viscous(p).cwiseProduct(v_mps);
}

PatchStep step(const PatchParams& p, double theta, const Eigen::Vector2d& z_m,
               const Eigen::Vector2d& v_mps, double dt_s) noexcept {
  PatchStep out;
  const Params& q = p.longitudinal;
  const double speed = v_mps.norm();
  // the Stribeck curve g and its slope from one exponential
  const double stribeck = std::exp(-speed / q.v_s_mps);
  const double h = std::max(q.mu_c + (q.mu_s - q.mu_c) * stribeck, kMinG);
  const Eigen::Vector2d k0 = stiffness(p), k1 = damping(p), k2 = viscous(p);
  const Eigen::Vector2d a = theta * speed / h * k0;
  // d(theta |v| / g(|v|)) / d|v|, zero where g is floored
  const double dh = h > kMinG ? -(q.mu_s - q.mu_c) / q.v_s_mps * stribeck : 0.0;
  const double dq = theta * (h - speed * dh) / (h * h);
  Eigen::Vector2d z_mean = Eigen::Vector2d::Zero();
  // reciprocals once: the closed forms below divide by dt, a and |v| many times
  const double inv_dt = 1.0 / dt_s;
  const double da_per_v = speed > 0.0 ? dq / speed : 0.0;
  double em1 = 0.0, inv_a = 0.0;
  for (int i = 0; i < 2; ++i) {
    // bristle update: exact for frozen slip speed, the same closed form as lugre::advance_z
    const double x = a[i] * dt_s;
    if (i == 0 || a[1] != a[0]) {  // isotropic: one exponential
      em1 = std::expm1(-x);
      inv_a = x > 1e-12 ? 1.0 / a[i] : 0.0;
    }
    const double decay = 1.0 + em1;
    const double gain = x > 1e-12 ? -em1 * inv_a : dt_s;
    out.z_m[i] = z_m[i] * decay + v_mps[i] * gain;
    // bristle rate over the step: the secant, which follows a drifting sliding equilibrium
    out.z_dot_mps[i] = (out.z_m[i] - z_m[i]) * inv_dt;
    // mean deflection over the step (the exact solution's integral / dt): the force MuJoCo
    // holds over the step then carries the exact impulse; gbar = int_0^dt gain(t) dt
    const double gbar =
        x > 1e-4 ? (dt_s - gain) * inv_a : dt_s * dt_s * (0.5 - x / 6.0 + x * x / 24.0);
    z_mean[i] = (z_m[i] * gain + v_mps[i] * gbar) * inv_dt;
    // slope: d force / d v_i including the rate's dependence on |v|
    const double da = k0[i] * da_per_v * v_mps[i];
    const double dgain = x > 1e-6 ? (dt_s * decay - gain) * inv_a : -0.5 * dt_s * dt_s;
    const double dgbar = x > 1e-4 ? (dt_s * (1.0 - decay) - 2.0 * a[i] * gbar) * inv_a * inv_a
                                  : dt_s * dt_s * dt_s * (-1.0 / 6.0 + x / 12.0);
    const double dz_end = gain + (-dt_s * decay * z_m[i] + v_mps[i] * dgain) * da;
    const double dz_mean = (gbar + (z_m[i] * dgain + v_mps[i] * dgbar) * da) * inv_dt;
    out.slope_s_per_m[i] = k0[i] * dz_mean + k1[i] * inv_dt * dz_end + k2[i];
  }
  out.force_per_load =
      k0.cwiseProduct(z_mean) + k1.cwiseProduct(out.z_dot_mps) + k2.cwiseProduct(v_mps);
  return out;
}

}  // namespace wheeltwin::control::lugre
