// LuGre dynamic friction for a tyre contact patch, normalised by the normal load (the
// dissertation, ch. 3.3, eq. 3.25-3.26). The one implementation shared by the controllers' reduced
// plants and the twin's tyre contact.
#pragma once

namespace wheeltwin::control::lugre {

/// Normalised LuGre parameters of one tyre. Defaults are the lumped tyre values of
/// Canudas de Wit et al. (2003), "Dynamic friction models for road/tire longitudinal
/// interaction", Vehicle System Dynamics 39(3), table 1.
struct Params {
  double sigma0_per_m = 40.0;      ///< Normalised bristle stiffness sigma0 [1/m].
  double sigma1_s_per_m = 4.9487;  ///< Normalised bristle damping sigma1 [s/m].
  double sigma2_s_per_m = 0.0018;  ///< Normalised viscous friction sigma2 [s/m].
  double mu_c = 0.5;               ///< Normalised Coulomb friction [-].
  double mu_s = 0.9;               ///< Normalised static friction [-].
  double v_s_mps = 12.5;           ///< Stribeck velocity [m/s].
};

/// Smallest value g() returns, so that 1/g stays finite for any parameters [-].
inline constexpr double kMinG = 1e-6;

/// Stribeck curve h(v) = mu_c + (mu_s - mu_c) exp(-|v / v_s|) at slip speed v_mps [m/s],
/// floored at kMinG [-].
double g(const Params& p, double v_mps) noexcept;

/// Steady-sliding friction per unit normal load at constant slip speed v_mps [m/s] on road
/// condition theta [-]: h(v)/theta sgn(v) + sigma2 v [-].
double steady_force_per_load(const Params& p, double theta, double v_mps) noexcept;

/// lambda = theta sigma0 |v| z / h(v): the nonlinear part of the bristle rate [m/s].
double lambda(const Params& p, double theta, double z_m, double v_mps) noexcept;

/// Bristle rate z' = v - theta sigma0 |v| / h(v) z [m/s] for deflection z_m [m] and slip
/// speed v_mps [m/s].
double z_dot(const Params& p, double theta, double z_m, double v_mps) noexcept;

/// Bristle deflection after dt_s [s] with the slip speed v_slip_mps [m/s] frozen: the exact
/// exponential solution of z' = v - a z, a = theta sigma0 |v| / h(v) >= 0. At v = 0 the
/// deflection stays constant. Returns the new deflection [m].
double advance_z(const Params& p, double theta, double z_m, double v_slip_mps,
                 double dt_s) noexcept;

/// Friction force per unit normal load sigma0 z + sigma1 z' + sigma2 v [-] from the bristle
/// deflection z_m [m], its rate z_dot_mps [m/s] and the slip speed v_mps [m/s].
double force_per_load(const Params& p, double z_m, double z_dot_mps, double v_mps) noexcept;

/// force_per_load() with z' taken from the bristle ODE at (theta, z_m, v_mps) [-].
double ode_force_per_load(const Params& p, double theta, double z_m, double v_mps) noexcept;

}  // namespace wheeltwin::control::lugre
