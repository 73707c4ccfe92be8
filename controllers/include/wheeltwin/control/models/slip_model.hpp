// Reduced dynamics of the platform with longitudinal wheel slip (the dissertation,
// ch. 3.3, eq. 3.25-3.26): the body and each drive wheel are separate bodies coupled
// through a LuGre friction force at each contact patch. No lateral slip.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control::models {

/// Static drive-wheel normal loads [right, left] [N]: the weight m g shared between the drive
/// axle and casters a distance caster_wheelbase_m [m] ahead of it, with the whole chair's
/// centre of mass x_G = (m - 2 m_w) d / m ahead of the axle (the drive wheels' own mass sits
/// on it); m g (L - x_G) / (2 L) on each drive wheel.
Eigen::Vector2d static_normal_loads(const PlatformParams& platform, double caster_wheelbase_m);

/// The six-state slip model. State x = [w_r, w_l, w, v, z_r, z_l]: wheel spin rates [rad/s],
/// body yaw rate [rad/s], body speed [m/s], bristle deflections [m]. Road condition theta
/// [right, left] [-] enters every call. Writing lambda_i = theta_i sigma0 |v_si| z_i / h(v_si),
///   eta' = body_rest(x) + M3 [w_r, w_l],   [w_r, w_l]' = wheel_rest(x) + M6 tau,
/// where body_rest and wheel_rest hold everything except the explicit wheel-speed and torque
/// terms (lambda is kept inside the rests, as in the dissertation). Allocation-free.
class SlipModel {
 public:
  using State = Eigen::Matrix<double, 6, 1>;
  static constexpr int kWheelR = 0, kWheelL = 1, kYawRate = 2, kSpeed = 3, kBristleR = 4,
                       kBristleL = 5;

  /// platform: masses and geometry; tyre: LuGre parameters of both tyres; normal_load_N:
  /// drive-wheel normal loads [right, left] [N].
  SlipModel(const PlatformParams& platform, const lugre::Params& tyre,
            const Eigen::Vector2d& normal_load_N);
  /// An unconfigured model (all matrices zero), to be assigned before use.
  SlipModel() noexcept = default;

  /// Replaces the normal loads [N] (a measured or estimated load each control period).
  void set_normal_load_N(const Eigen::Vector2d& normal_load_N) noexcept;
  const Eigen::Vector2d& normal_load_N() const noexcept { return Fn_; }

  /// Contact-patch slip speeds [v_sr, v_sl] = [r w_r - v - R w, r w_l - v + R w] [m/s].
  Eigen::Vector2d slip_speed(const State& x) const noexcept;
  /// lambda_i = theta_i sigma0 |v_si| z_i / h(v_si) [m/s].
  Eigen::Vector2d lambda(const State& x, const Eigen::Vector2d& theta) const noexcept;
  /// Bristle rates [z_r', z_l'] [m/s].
  Eigen::Vector2d bristle_rate(const State& x, const Eigen::Vector2d& theta) const noexcept;
  /// Friction forces on the body [F_r, F_l] [N], positive forwards.
  Eigen::Vector2d friction_force(const State& x, const Eigen::Vector2d& theta) const noexcept;

  /// d eta' / d [w_r, w_l] at fixed lambda: [[c_r/m, c_l/m], [R c_r/J_w, -R c_l/J_w]],
  /// c_i = F_n,i (sigma1 + sigma2) r, 2x2 [m/s^2 per rad/s, rad/s^2 per rad/s].
  const Eigen::Matrix2d& M3() const noexcept { return M3_; }
  /// d [w_r, w_l]' / d tau = diag(1/I_w), 2x2 [1/(kg m^2)].
  const Eigen::Matrix2d& M6() const noexcept { return M6_; }
  /// eta' - M3 [w_r, w_l] [m/s^2, rad/s^2].
  Eigen::Vector2d body_rest(const State& x, const Eigen::Vector2d& theta) const noexcept;
  /// [w_r, w_l]' - M6 tau = -r F / I_w [rad/s^2].
  Eigen::Vector2d wheel_rest(const State& x, const Eigen::Vector2d& theta) const noexcept;
  /// Body accelerations [v', w'] [m/s^2, rad/s^2].
  Eigen::Vector2d eta_dot(const State& x, const Eigen::Vector2d& theta) const noexcept;
  /// The full state derivative for wheel torques tau_Nm [N m].
  State xdot(const State& x, const Eigen::Vector2d& tau_Nm,
             const Eigen::Vector2d& theta) const noexcept;

  /// Body yaw inertia J_w = I + (m - 4 m_w) d^2 about P [kg m^2].
  double yaw_inertia_kgm2() const noexcept { return J_; }
  const PlatformParams& platform() const noexcept { return p_; }
  const lugre::Params& tyre() const noexcept { return tyre_; }

 private:
  PlatformParams p_{};
  lugre::Params tyre_{};
  Eigen::Vector2d Fn_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d M3_ = Eigen::Matrix2d::Zero(), M6_ = Eigen::Matrix2d::Zero();
  double J_ = 0.0;   // I + (m - 4 m_w) d^2 [kg m^2]
  double md_ = 0.0;  // (m - 2 m_w) d [kg m]
};

}  // namespace wheeltwin::control::models
