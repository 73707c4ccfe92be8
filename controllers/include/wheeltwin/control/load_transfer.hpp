// Quasi-static drive-wheel normal loads of the chair from the specific force at its centre of
// mass: longitudinal transfer between the drive axle and the casters, lateral transfer across
// the drive axle (load transfer, the issue's "loads from accelerations, attitude, CoM height
// and geometry"). Rigid chassis, no pitch or roll acceleration, vertical acceleration ignored.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Geometry of the load split, derived once from PlatformParams.
struct LoadGeometry {
  double m_kg = 0.0;         ///< Total mass m [kg].
  double x_G_m = 0.0;        ///< Whole chair's centre of mass ahead of P, (m - 2 m_w) d / m [m].
  double h_m = 0.0;          ///< Its height above the floor h_cg [m].
  double wheelbase_m = 0.0;  ///< Drive axle to caster contacts L [m].
  double R_m = 0.0;          ///< Half track of the drive wheels [m].
  double roll_share = 0.0;   ///< Share of the roll moment the drive axle carries [-].
};

/// The geometry of platform. roll_share in (0, 1], or 0 for the static share (L - x_G) / L
/// of the weight on the drive axle. Returns kInvalidParameter unless h_cg_m > 0,
/// wheelbase_m > x_G and roll_share is 0 or in (0, 1].
Status make_load_geometry(const PlatformParams& platform, double roll_share,
                          LoadGeometry* out) noexcept;

/// Specific force (acceleration minus gravity) at the chair's centre of mass in the chassis
/// frame (x forward, y left, z up) [m/s^2]: the planar acceleration of a point x_G ahead of P
/// for body speed v_mps, yaw rate w_radps and their rates v_dot_mps2, w_dot_radps2, plus
/// gravity g_mps2 seen at roll_rad, pitch_rad (Z-Y-X Euler angles, pitch positive nose down).
Eigen::Vector3d com_specific_force(const LoadGeometry& g, double v_mps, double w_radps,
                                   double v_dot_mps2, double w_dot_radps2, double roll_rad,
                                   double pitch_rad, double g_mps2) noexcept;

/// Drive-wheel normal loads [right, left] [N] for the specific force f_mps2 at the centre of
/// mass: axle load N_a = m ((L - x_G) f_z + h f_x) / L, difference
/// N_r - N_l = roll_share m h f_y / R, each wheel N_a / 2 -+ half the difference.
Eigen::Vector2d drive_wheel_loads(const LoadGeometry& g, const Eigen::Vector3d& f_mps2) noexcept;

/// d [N_r, N_l] / d [f_x, f_y] [kg]: the load sensitivity to the horizontal specific force.
Eigen::Matrix2d drive_wheel_load_jacobian(const LoadGeometry& g) noexcept;

}  // namespace wheeltwin::control
