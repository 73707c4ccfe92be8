// Backstepping through the body AND the wheel dynamics with LuGre slip (the
// dissertation, ch. 5). Also the body step shared with the sliding-mode laws.
#pragma once

#include <array>

#include "wheeltwin/control/backstepping.hpp"
#include "wheeltwin/control/backstepping_robust.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/models/slip_model.hpp"
#include "wheeltwin/control/tracking_law.hpp"

namespace wheeltwin::control {

/// The first two steps of the slip backstepping design at one instant:
/// 1. kinematic: alpha(e), z1 = eta - alpha;
/// 2. body: with eta' = body_rest + M3 [w_r, w_l] (models::SlipModel), the desired wheel speeds
///    w_d = M3^-1 (a_d - body_rest), a_d = alpha' + [e_x ; sin(e_th)/k_y] - K1 z1 (+ a robust
///    term for the robust variants), so that z1' = a_d - alpha' + M3 z2, z2 = [w_r, w_l] - w_d.
/// w_d' comes from a command filter: the finite difference of w_d over the control period,
/// low-passed with time constant wd_filter_s (0: raw difference).
/// Traction limit: in sliding the available friction falls as the slip grows, while the
/// design treats lambda as independent of the wheel speeds, so an acceleration beyond the
/// road's grip would ask for ever faster wheels. w_d is therefore clamped to slip speeds
/// within +- slip_limit_mps of the rim's body speed (v +- R w); while the clamp binds the
/// Lyapunov decrease does not hold (as with a torque limit) and the errors decay at the rate
/// the road allows.
class SlipBodyStep {
 public:
  /// Stores the platform, the tyre, the kinematic and body gains (k_body [1/s]) and the
  /// command-filter time constant [s].
  void configure(const PlatformParams& platform, const lugre::Params& tyre,
                 const KinematicGains& kin, const Eigen::Vector2d& k_body, double wd_filter_s,
                 double slip_limit_mps) noexcept;
  /// Forgets the command filter and the saturation compensation.
  void reset() noexcept;
  /// Saturation compensation of command-filtered backstepping (Farrell, Polycarpou, Sharma
  /// and Dong 2009, "Command filtered backstepping", IEEE TAC 54(6)): with it on, the filter
  ///   xi1' = -K1 xi1 + M3 (w_d - w_d,unclamped) + M3 xi2,  xi2' = -K2 xi2 + (tau_applied -
  ///   tau)/I_w
  /// carries the part of z1 and z2 that the traction clamp on w_d and the torque limits cause,
  /// and the cross term becomes M3' (z1 - xi1): the wheel step no longer chases the error a
  /// limit made. Off (the default) the law is the dissertation's.
  void set_compensation(bool on) noexcept { compensate_ = on; }
  bool compensating() const noexcept { return compensate_; }
  /// After the loop's limits: the torque applied [N m] and the law's torque it replaced
  /// [N m], with K2 [1/s] of the wheel step (the shortfall drives xi2, the applied torque the
  /// wheel observer).
  void on_applied(const Eigen::Vector2d& applied_Nm, const Eigen::Vector2d& law_Nm,
                  const Eigen::Vector2d& k_wheel) noexcept;
  /// With the compensation on, the wheel-torque disturbance observer: the torque each wheel
  /// needs beyond the model's, d = I_w w' - I_w wheel_rest - tau_applied, from the measured
  /// wheel acceleration and the torque actually applied, low-passed at kWheelObserverHz. The
  /// wheel step subtracts it from its torque. It carries what the law's one-dimensional LuGre
  /// wheel misses on a real tyre (the friction a sideways-slipping patch does not transmit,
  /// a rolling resistance), so a wheel the model would hold at its desired speed is held
  /// there; on the model's own plant it stays near zero. Zero with the compensation off.
  const Eigen::Vector2d& wheel_disturbance_Nm() const noexcept { return d_hat_Nm_; }
  /// The desired wheel speeds within [lo, hi] [rad/s] whose model body acceleration M3 w
  /// comes closest to b = a_d - body_rest, the braking demand first (used by update() while
  /// the traction clamp binds and the compensation is on): braking (a_d against the chair's
  /// speed), its longitudinal part is met as far as the clamp allows and the yaw part along
  /// what remains; otherwise the yaw part first. The per-wheel clamp it replaces lets
  /// a turn that the inner wheel cannot brake push the chair forward on the outer wheel.
  static Eigen::Vector2d allocate(const Eigen::Matrix2d& M, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                  bool braking) noexcept;
  /// Bandwidth of the wheel-torque disturbance observer [Hz].
  static constexpr double kWheelObserverHz = 5.0;
  /// The compensation states xi1 [m/s, rad/s] and xi2 [rad/s].
  const Eigen::Vector2d& xi1() const noexcept { return xi1_; }
  const Eigen::Vector2d& xi2() const noexcept { return xi2_; }
  /// Runs steps 1 and 2 for state (wheel speeds, eta, bristles, loads, theta all used) and ref.
  /// robust: nullptr for the nominal design, else the bound of backstepping_robust.hpp on
  /// the body mass and inertia. Returns kNumericalFailure when a normal load or theta is not
  /// positive (M3 singular), else kOk.
  Status update(const PlantState& state, const Reference& ref, double dt_s,
                const RobustBoundGains* robust) noexcept;

  const KinematicStep& kinematic() const noexcept { return kin_step_; }
  /// Desired wheel speeds w_d and their filtered derivative [rad/s, rad/s^2].
  const Eigen::Vector2d& w_d() const noexcept { return w_d_; }
  const Eigen::Vector2d& w_d_dot() const noexcept { return w_d_dot_; }
  /// Wheel-speed error z2 = [w_r, w_l] - w_d [rad/s].
  const Eigen::Vector2d& z2() const noexcept { return z2_; }
  /// The cross term M3' z1 that the wheel step must cancel or dominate [rad/s^2 units of z2'].
  const Eigen::Vector2d& coupling() const noexcept { return coupling_; }
  /// Model of the configured platform with this step's loads, and the state it was fed.
  const models::SlipModel& model() const noexcept { return model_; }
  const models::SlipModel::State& x() const noexcept { return x_; }
  const Eigen::Vector2d& theta() const noexcept { return theta_; }
  /// The model's wheel accelerations at zero torque at the last update [rad/s^2].
  const Eigen::Vector2d& wheel_rest_radps2() const noexcept { return wheel_rest_radps2_; }
  /// True when the traction limit clamped w_d in the last update().
  bool traction_limited() const noexcept { return traction_limited_; }
  /// V = V1 + z1'z1/2 + z2'z2/2.
  double lyapunov() const noexcept;

 private:
  models::SlipModel model_;
  KinematicGains kin_{};
  Eigen::Vector2d k_body_ = Eigen::Vector2d::Zero();
  double wd_filter_s_ = 0.0;
  double slip_limit_mps_ = 0.0;
  bool traction_limited_ = false;
  KinematicStep kin_step_{};
  models::SlipModel::State x_ = models::SlipModel::State::Zero();
  Eigen::Vector2d theta_ = Eigen::Vector2d::Ones();
  Eigen::Vector2d wheel_rest_radps2_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_d_ = Eigen::Vector2d::Zero(), w_d_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_d_dot_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d z2_ = Eigen::Vector2d::Zero(), coupling_ = Eigen::Vector2d::Zero();
  bool have_prev_ = false;
  bool compensate_ = false;
  double dt_s_ = 0.0;
  Eigen::Vector2d xi1_ = Eigen::Vector2d::Zero(), xi2_ = Eigen::Vector2d::Zero();
  // wheel observer: the estimate, and the last step's wheel speeds, model rest torque and
  // applied torque
  Eigen::Vector2d d_hat_Nm_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_prev_radps_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d rest_prev_Nm_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d applied_prev_Nm_ = Eigen::Vector2d::Zero();
  bool have_applied_ = false;
};

/// Reads the tyre gains sigma0, sigma1, sigma2, mu_c, mu_s, v_s from values[first..first+5].
lugre::Params tyre_from_gains(std::span<const double> values, std::size_t first) noexcept;

/// Backstepping law 4.4. Step 3, wheels: with [w_r, w_l]' = wheel_rest + M6 tau,
/// tau = M6^-1 (-wheel_rest + w_d' + gamma), gamma = -M3' z1 - K2 z2, giving
/// V' = -k_x e_x^2 - v_r k_th sin^2(e_th)/k_y - z1'K1 z1 - z2'K2 z2 up to the command-filter
/// error in w_d'. Reads the bristle states, normal loads and theta (needs_friction_state()).
/// The tyre parameters are gains (defaults: lugre::Params). No integrator: a clipped torque
/// winds nothing up; the command filter keeps following w_d. Under the ControlLoop's traction
/// stage the saturation compensation of SlipBodyStep is on.
class BacksteppingSlipLaw final : public TrackingLaw {
 public:
  static constexpr const char* kName = "backstepping_slip";
  static constexpr std::array<GainSpec, 14> kGains{{
      BacksteppingLaw::kGains[0],
      BacksteppingLaw::kGains[1],
      BacksteppingLaw::kGains[2],
      {"k1", 5.0, 0.0, 200.0, "1/s", "body speed error gain"},
      {"k2", 5.0, 0.0, 200.0, "1/s", "yaw rate error gain"},
      {"k_wheel", 40.0, 0.0, 1000.0, "1/s", "wheel speed error gain K2"},
      {"wd_filter_s", 0.01, 0.0, 1.0, "s", "time constant of the w_d' command filter"},
      {"slip_limit_mps", 0.2, 1e-3, 100.0, "m/s", "largest desired slip speed (traction limit)"},
      {"sigma0", lugre::Params{}.sigma0_per_m, 1e-3, 1e6, "1/m", "LuGre bristle stiffness"},
      {"sigma1", lugre::Params{}.sigma1_s_per_m, 1e-3, 1e4, "s/m", "LuGre bristle damping"},
      {"sigma2", lugre::Params{}.sigma2_s_per_m, 0.0, 1e2, "s/m", "LuGre viscous term"},
      {"mu_c", lugre::Params{}.mu_c, 1e-3, 10.0, "-", "LuGre Coulomb friction"},
      {"mu_s", lugre::Params{}.mu_s, 1e-3, 10.0, "-", "LuGre static friction"},
      {"v_s", lugre::Params{}.v_s_mps, 1e-3, 1e3, "m/s", "LuGre Stribeck velocity"},
  }};

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  bool needs_friction_state() const noexcept override { return true; }
  const lugre::Params* tyre_model() const noexcept override { return &body_.model().tyre(); }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  void reset() noexcept override { body_.reset(); }
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;
  void on_applied(const Eigen::Vector2d& applied_Nm) noexcept override;
  void set_saturation_compensation(bool on) noexcept override { body_.set_compensation(on); }
  double lyapunov() const noexcept override { return body_.lyapunov(); }

  const SlipBodyStep& body() const noexcept { return body_; }

 private:
  SlipBodyStep body_;
  Eigen::Vector2d k_wheel_ = Eigen::Vector2d::Zero();    // K2 [1/s]
  Eigen::Vector2d torque_Nm_ = Eigen::Vector2d::Zero();  // the last unlimited torque
};

}  // namespace wheeltwin::control
