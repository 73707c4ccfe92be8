// Backstepping with a Lyapunov-redesign robust term (the dissertation,
// ch. 4.3): the computed torque uses the configured (nominal) platform as the estimates Mhat,
// Vhat, and a robust term dominates the bounded effect of the true platform being different.
#pragma once

#include "wheeltwin/control/backstepping.hpp"

namespace wheeltwin::control {

/// Saturation sat(x) = clamp(x, -1, 1).
inline double sat(double x) noexcept {
  return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
}

/// How large the platform's uncertainty is taken to be, and the boundary layer.
struct RobustBoundGains {
  double uncertainty = 0.0;  ///< delta: true body mass and inertia within (1 +- delta) x nominal.
  double margin = 0.0;       ///< Added to the bound [same unit as the rows of u].
  double phi = 0.0;          ///< Boundary-layer width on z [same unit as z]; 0 gives sign().
};

/// Per-axis bound on the mismatch acceleration delta = E u + Mbar^-1 h of a computed torque
/// through diagonal inertia estimates M_diag, for commanded acceleration u and body speeds eta.
/// With eps = delta/(1 - delta) >= |E_ii| and the Coriolis mismatch
/// |h_i| <= delta |md| [w^2, |w v|]_i, taking the robust term a into account (delta contains
/// E a): rho_i = (eps |u_i| + delta |md| [w^2, |w v|]_i / ((1 - delta) M_ii)) / (1 - eps)
/// + margin. md = (m - 2 m_w) d of the nominal platform [kg m]. Requires delta < 0.5.
Eigen::Vector2d robust_bound(const RobustBoundGains& gains, const Eigen::Vector2d& u,
                             const Eigen::Vector2d& eta, const Eigen::Vector2d& M_diag,
                             double md) noexcept;

/// The robust term a_i = -rho_i sat(z_i / phi) (-rho_i sgn(z_i) for phi = 0): outside the
/// boundary layer z_i (a_i + delta_i) <= 0 whenever rho_i >= |delta_i|.
Eigen::Vector2d robust_term(const Eigen::Vector2d& z, const Eigen::Vector2d& rho,
                            double phi) noexcept;

/// Backstepping 4.2 plus the robust term: u = u_bs + a, a = robust_term(z, robust_bound(u_bs)).
/// Outside the boundary layer V' <= -k_x e_x^2 - ... - z'K z as in 4.2 for any platform within
/// the stated uncertainty; inside it the errors stay ultimately bounded by about phi.
/// When the loop clips the torque nothing winds up (no integrator).
class BacksteppingRobustLaw final : public BacksteppingLaw {
 public:
  static constexpr const char* kName = "backstepping_robust";
  static constexpr std::array<GainSpec, 8> kGains{{
      BacksteppingLaw::kGains[0],
      BacksteppingLaw::kGains[1],
      BacksteppingLaw::kGains[2],
      BacksteppingLaw::kGains[3],
      BacksteppingLaw::kGains[4],
      {"uncertainty", 0.35, 0.0, 0.45, "-", "relative bound on the body mass and inertia error"},
      {"rho_margin", 0.05, 0.0, 100.0, "m/s^2", "margin added to the robust bound"},
      {"phi", 0.05, 1e-6, 10.0, "m/s", "boundary-layer width of the robust term"},
  }};

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;

  /// The robust term a of the last compute() [m/s^2, rad/s^2].
  const Eigen::Vector2d& robust_acceleration() const noexcept { return a_; }

 private:
  RobustBoundGains robust_{};
  Eigen::Vector2d a_ = Eigen::Vector2d::Zero();
};

}  // namespace wheeltwin::control
