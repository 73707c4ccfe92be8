// Coupled two-dimensional LuGre contact patch (in the spirit of Velenis, Tsiotras and Canudas
// de Wit 2005): a vector slip velocity drives a vector bristle deflection, and traction and
// cornering share one friction budget. Built on the one-dimensional model in lugre.hpp and
// identical to it for purely longitudinal slip.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/lugre.hpp"

namespace wheeltwin::control::lugre {

/// Parameters of a patch: the longitudinal LuGre set (its Stribeck curve is the one friction
/// budget, applied to the slip magnitude) and lateral stiffness and damping, which may differ
/// (anisotropic bristles). Units as in Params.
struct PatchParams {
  Params longitudinal{};               ///< Longitudinal set; its mu_c, mu_s, v_s are shared.
  double sigma0_lat_per_m = 40.0;      ///< Lateral normalised bristle stiffness [1/m].
  double sigma1_lat_s_per_m = 4.9487;  ///< Lateral normalised bristle damping [s/m].
  double sigma2_lat_s_per_m = 0.0018;  ///< Lateral normalised viscous friction [s/m].
};

/// Patch parameters with the lateral terms equal to the longitudinal ones (isotropic).
PatchParams isotropic(const Params& p) noexcept;

/// Diagonal stiffness [sigma0_x, sigma0_y] [1/m].
Eigen::Vector2d stiffness(const PatchParams& p) noexcept;
/// Diagonal damping [sigma1_x, sigma1_y] [s/m].
Eigen::Vector2d damping(const PatchParams& p) noexcept;
/// Diagonal viscous terms [sigma2_x, sigma2_y] [s/m].
Eigen::Vector2d viscous(const PatchParams& p) noexcept;

/// Bristle relaxation rates a_i = theta sigma0_i |v| / g(|v|) for the slip velocity v_mps
/// (2, [m/s]: longitudinal, lateral) on road condition theta [-]; both 0 at zero slip [1/s].
Eigen::Vector2d relaxation_rates(const PatchParams& p, double theta,
                                 const Eigen::Vector2d& v_mps) noexcept;

/// Bristle rate z' = v - a .* z (2, [m/s]) for deflection z_m (2, [m]).
Eigen::Vector2d z_dot(const PatchParams& p, double theta, const Eigen::Vector2d& z_m,
                      const Eigen::Vector2d& v_mps) noexcept;

/// Bristle deflection after dt_s [s] with the slip velocity frozen: per component the exact
/// solution z e^(-a dt) + v (1 - e^(-a dt)) / a (v dt where a = 0). Returns z (2, [m]).
Eigen::Vector2d advance_z(const PatchParams& p, double theta, const Eigen::Vector2d& z_m,
                          const Eigen::Vector2d& v_mps, double dt_s) noexcept;

/// Friction force per unit normal load sigma0 .* z + sigma1 .* z' + sigma2 .* v (2, [-]).
Eigen::Vector2d force_per_load(const PatchParams& p, const Eigen::Vector2d& z_m,
                               const Eigen::Vector2d& z_dot_mps,
                               const Eigen::Vector2d& v_mps) noexcept;

/// Steady sliding at constant slip velocity v_mps: g(|v|)/theta v/|v| + sigma2 .* v (2, [-]);
/// the Coulomb-Stribeck part always lies on one friction circle of radius g/theta.
Eigen::Vector2d steady_force_per_load(const PatchParams& p, double theta,
                                      const Eigen::Vector2d& v_mps) noexcept;

/// One step of a patch with the slip velocity frozen over the step.
struct PatchStep {
  Eigen::Vector2d z_m;        ///< Deflection at the end of the step [m].
  Eigen::Vector2d z_dot_mps;  ///< Bristle rate over the step, (z_end - z) / dt [m/s].
  /// Force per unit load over the step [-]: sigma0 times the step's mean deflection (the
  /// exact solution's average, so that a force held over the step carries the exact
  /// impulse), plus sigma1 times the secant rate and sigma2 times the slip.
  Eigen::Vector2d force_per_load;
  /// Diagonal of d(force_per_load)/d(v) of this step (the relaxation rates' dependence on |v|
  /// included) [s/m]: the damping an implicit treatment of the patch needs. Near zero in
  /// steady sliding, negative on a falling Stribeck curve.
  Eigen::Vector2d slope_s_per_m;
};

/// Advances a patch by dt_s [s] (> 0) at slip velocity v_mps from deflection z_m and returns
/// the end-of-step deflection and the step's mean force; the force uses the bristle rate over
/// the step (the secant), so that in sliding it follows the drifting equilibrium the ODE's z'
/// follows.
PatchStep step(const PatchParams& p, double theta, const Eigen::Vector2d& z_m,
               const Eigen::Vector2d& v_mps, double dt_s) noexcept;

}  // namespace wheeltwin::control::lugre
