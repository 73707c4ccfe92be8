// Backstepping through the no-slip dynamics (the dissertation, ch. 4.1, eq. 4.13-4.16):
// the Kanayama kinematic law gives virtual body speeds alpha, and a computed torque through
// the no-slip model makes the body speeds follow them. Also the kinematic step every
// backstepping law of the library shares.
#pragma once

#include <array>

#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/control/tracking_law.hpp"

namespace wheeltwin::control {

/// The gains every backstepping law shares, in this order at the front of its table.
inline constexpr GainSpec kGainKx{"k_x", 2.0, 1e-6, 100.0, "1/s", "longitudinal error gain"};
inline constexpr GainSpec kGainKy{"k_y", 4.0, 1e-6, 100.0, "1/m^2", "lateral error gain"};
inline constexpr GainSpec kGainKth{"k_th", 3.0, 1e-6, 100.0, "1/m", "heading error gain"};

/// Gains of the kinematic law alpha (k_x [1/s], k_y [1/m^2], k_th [1/m], all > 0).
struct KinematicGains {
  double k_x = 0.0, k_y = 0.0, k_th = 0.0;
};

/// The first backstepping step for axle midpoint P, at one instant.
struct KinematicStep {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();          ///< Error [e_x [m], e_y [m], e_th [rad]].
  Eigen::Vector2d e_dot = Eigen::Vector2d::Zero();      ///< [e_x', e_y'] [m/s].
  Eigen::Vector2d alpha = Eigen::Vector2d::Zero();      ///< Virtual body speeds [m/s, rad/s].
  Eigen::Vector2d alpha_dot = Eigen::Vector2d::Zero();  ///< Analytic d alpha/dt.
  Eigen::Vector2d z = Eigen::Vector2d::Zero();          ///< eta - alpha.
  Eigen::Vector2d cross = Eigen::Vector2d::Zero();      ///< [e_x, sin(e_th)/k_y]: -(dV1/de g)'.
  double V1 = 0.0;  ///< (e_x^2 + e_y^2)/2 + (1 - cos e_th)/k_y [m^2].
};

/// alpha = [v_r cos e_th + k_x e_x ; w_r + v_r (k_y e_y + k_th sin e_th)] and its time
/// derivative from the error dynamics of P (e_x' = w e_y - v + v_r cos e_th,
/// e_y' = -w e_x + v_r sin e_th, e_th' = w_r - w) with the reference accelerations ref.eta_dot.
/// pose_P and eta are the platform's pose and body speeds. Never allocates.
KinematicStep kinematic_step(const KinematicGains& gains, const Eigen::Vector3d& pose_P,
                             const Eigen::Vector2d& eta, const Reference& ref) noexcept;

/// Backstepping law 4.2. With z = eta - alpha and V = V1 + z'z/2, the body acceleration
/// u = alpha' + [e_x - k1 z_1 ; sin(e_th)/k_y - k2 z_2] gives V' = -k_x e_x^2
/// - v_r k_th sin^2(e_th)/k_y - k1 z_1^2 - k2 z_2^2 <= 0 for v_r >= 0; the torque is the
/// computed torque Bbar^-1 (Mbar u + Vbar eta) of the configured platform. The law holds no
/// integrator: when the loop clips the torque nothing winds up, the errors just decay more
/// slowly (or grow while the limit binds).
class BacksteppingLaw : public TrackingLaw {
 public:
  static constexpr const char* kName = "backstepping";
  static constexpr std::array<GainSpec, 5> kGains{{
      kGainKx,
      kGainKy,
      kGainKth,
      {"k1", 10.0, 0.0, 200.0, "1/s", "body speed error gain"},
      {"k2", 10.0, 0.0, 200.0, "1/s", "yaw rate error gain"},
  }};

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  void reset() noexcept override;
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;
  double lyapunov() const noexcept override { return lyapunov_; }

  /// The kinematic step and the commanded body acceleration u of the last compute().
  const KinematicStep& step() const noexcept { return step_; }
  const Eigen::Vector2d& acceleration() const noexcept { return u_; }

 protected:
  /// The nominal acceleration u before any robust term.
  Eigen::Vector2d nominal_acceleration() const noexcept;
  /// Reads the five shared gains k_x, k_y, k_th, k1, k2 from specs (which start with them).
  Status configure_common(const PlatformParams& platform, std::span<const GainSpec> specs,
                          const GainSet& gains, std::span<double> values);

  KinematicGains kin_{};
  Eigen::Vector2d k_ = Eigen::Vector2d::Zero();  // body-speed gains [k1, k2] [1/s]
  models::NoSlipModel model_;
  KinematicStep step_{};
  Eigen::Vector2d u_ = Eigen::Vector2d::Zero();
  double lyapunov_ = 0.0;
};

}  // namespace wheeltwin::control
