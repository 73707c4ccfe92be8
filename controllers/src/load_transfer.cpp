#include "wheeltwin/control/load_transfer.hpp"

#include <cmath>

namespace wheeltwin::control {

Status make_load_geometry(const PlatformParams& platform, double roll_share,
                          LoadGeometry* out) noexcept {
  LoadGeometry g;
  g.m_kg = platform.m_kg;
  g.x_G_m = (platform.m_kg - 2.0 * platform.m_w_kg) * platform.d_m / platform.m_kg;
  g.h_m = platform.h_cg_m;
  g.wheelbase_m = platform.wheelbase_m;
  g.R_m = platform.R_m;
  const bool ok = positive_finite(g.m_kg) && positive_finite(g.h_m) && positive_finite(g.R_m) &&
                  std::isfinite(g.wheelbase_m) && g.wheelbase_m > g.x_G_m &&
                  std::isfinite(roll_share) && roll_share >= 0.0 && roll_share <= 1.0;
  if (!ok) return Status::kInvalidParameter;
  g.roll_share = roll_share > 0.0 ? roll_share : (g.wheelbase_m - g.x_G_m) / g.wheelbase_m;
  *out = g;
  return Status::kOk;
}

Eigen::Vector3d com_specific_force(const LoadGeometry& g, double v_mps, double w_radps,
                                   double v_dot_mps2, double w_dot_radps2, double roll_rad,
                                   double pitch_rad, double g_mps2) noexcept {
  // planar acceleration of a point x_G ahead of P, then gravity R' (0, 0, g) in the chassis
  const double a_x = v_dot_mps2 - g.x_G_m * w_radps * w_radps;
  const double a_y = v_mps * w_radps + g.x_G_m * w_dot_radps2;
  const double cp = std::cos(pitch_rad);
  return {a_x - g_mps2 * std::sin(pitch_rad), a_y + g_mps2 * cp * std::sin(roll_rad),
          g_mps2 * cp * std::cos(roll_rad)};
}

Eigen::Vector2d drive_wheel_loads(const LoadGeometry& g, const Eigen::Vector3d& f) noexcept {
  const double L = g.wheelbase_m;
  const double axle = g.m_kg * ((L - g.x_G_m) * f.z() + g.h_m * f.x()) / L;
  const double diff = g.roll_share * g.m_kg * g.h_m * f.y() / g.R_m;
  return {0.5 * (axle + diff), 0.5 * (axle - diff)};
}

Eigen::Matrix2d drive_wheel_load_jacobian(const LoadGeometry& g) noexcept {
  const double dx = 0.5 * g.m_kg * g.h_m / g.wheelbase_m;
  const double dy = 0.5 * g.roll_share * g.m_kg * g.h_m / g.R_m;
  Eigen::Matrix2d J;
  J << dx, dy, dx, -dy;
  return J;
}

}  // namespace wheeltwin::control
