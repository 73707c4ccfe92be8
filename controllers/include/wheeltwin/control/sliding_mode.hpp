// Backstepping + sliding mode on the wheel subsystem (the dissertation,
// ch. 6.1 and 6.3), with a boundary layer against chattering.
#pragma once

#include <array>

#include "wheeltwin/control/backstepping_slip.hpp"

namespace wheeltwin::control {

/// The slip law's 14 gains followed by tail: the gain tables of the sliding-mode laws.
template <std::size_t N>
constexpr std::array<GainSpec, N> with_slip_gains(const std::array<GainSpec, N - 14>& tail) {
  std::array<GainSpec, N> out{};
  for (std::size_t i = 0; i < 14; ++i) out[i] = BacksteppingSlipLaw::kGains[i];
  for (std::size_t i = 0; i < N - 14; ++i) out[14 + i] = tail[i];
  return out;
}

/// Switching gain and boundary layer of the sliding-mode laws.
inline constexpr GainSpec kGainRhoMargin{
    "rho_margin", 2.0, 0.0, 1e4, "rad/s^2", "switching gain added to the cross-term bound"};
inline constexpr GainSpec kGainPhi{
    "phi", 0.2, 0.0, 100.0, "rad/s", "boundary layer on the sliding surface (0: sign)"};

/// Law 4.5. Steps 1-2 as backstepping_slip (SlipBodyStep); on the wheels the sliding surface
/// s = z2 = [w_r, w_l] - w_d and tau = M6^-1 (-wheel_rest + w_d' - rho sat(s/phi) - K2 s),
/// rho_i = |(M3' z1)_i| + rho_margin, so that outside the boundary layer
/// V' <= -k_x e_x^2 - ... - z1'K1 z1 - s'K2 s - rho_margin |s|_1. phi = 0 gives the
/// discontinuous sign() law of the dissertation (chattering). No integrator: a clipped
/// torque winds nothing up.
class SlidingModeLaw : public TrackingLaw {
 public:
  static constexpr const char* kName = "sliding_mode";
  static constexpr std::array<GainSpec, 16> kGains =
      with_slip_gains<16>({kGainRhoMargin, kGainPhi});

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
  /// Switching gain rho of the last compute() [rad/s^2].
  const Eigen::Vector2d& rho() const noexcept { return rho_; }

 protected:
  /// Reads the 16 shared gains from the front of specs into values.
  Status configure_common(const PlatformParams& platform, std::span<const GainSpec> specs,
                          const GainSet& gains, std::span<double> values);
  /// Both laws' step: robust null for 4.5, the mass/inertia bound for 4.6.
  Status compute_with(const RobustBoundGains* robust, const PlantState& state, const Reference& ref,
                      double dt_s, Eigen::Vector2d* torque_Nm) noexcept;

  SlipBodyStep body_;
  Eigen::Vector2d k_wheel_ = Eigen::Vector2d::Zero();  // K2 [1/s]
  double rho_margin_ = 0.0;                            // [rad/s^2]
  double phi_ = 0.0;                                   // boundary layer on s [rad/s]
  Eigen::Vector2d rho_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d torque_Nm_ = Eigen::Vector2d::Zero();  // the last unlimited torque
};

/// Law 4.6: 4.5 with bounded unknown terms in both subsystems. The body step adds the robust
/// term of backstepping_robust.hpp (true body mass and inertia within (1 +- uncertainty) x
/// nominal) to a_d; on the wheels rho_i = (1 + eps) (|M3|' |z1|)_i + rho_margin,
/// eps = uncertainty/(1 - uncertainty), dominating the cross term of the true M3.
class SlidingModeRobustLaw final : public SlidingModeLaw {
 public:
  static constexpr const char* kName = "sliding_mode_robust";
  static constexpr std::array<GainSpec, 19> kGains = with_slip_gains<19>({
      kGainRhoMargin,
      kGainPhi,
      {"uncertainty", 0.35, 0.0, 0.45, "-", "relative bound on the body mass and inertia error"},
      {"body_margin", 0.05, 0.0, 100.0, "m/s^2", "margin of the body robust term"},
      {"body_phi", 0.05, 1e-6, 10.0, "m/s", "boundary layer of the body robust term"},
  });

  const char* name() const noexcept override { return kName; }
  std::span<const GainSpec> gain_specs() const noexcept override { return kGains; }
  Status configure(const PlatformParams& platform, const GainSet& gains) override;
  Status compute(const PlantState& state, const Reference& ref, double dt_s,
                 Eigen::Vector2d* torque_Nm) noexcept override;

 private:
  RobustBoundGains robust_{};
};

}  // namespace wheeltwin::control
