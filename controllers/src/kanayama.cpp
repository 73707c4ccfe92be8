#include "wheeltwin/control/kanayama.hpp"

#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control {

const std::array<GainSpec, 6> KanayamaLaw::kGains{{
    {"k_x", 1.5, 0.0, 100.0, "1/s", "longitudinal error gain"},
    {"k_y", 2.0, 0.0, 100.0, "1/m^2", "lateral error gain"},
    {"k_th", 3.0, 0.0, 100.0, "1/m", "heading error gain"},
    {"servo_kp", 60.0, 0.0, 1e4, "N m s/rad", "wheel-speed servo proportional gain"},
    {"servo_ki", 300.0, 0.0, 1e5, "N m/rad", "wheel-speed servo integral gain"},
    {"feedforward", 1.0, 0.0, 1.0, "-", "share of the no-slip inertia feedforward"},
}};

Status KanayamaLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> g{};
  if (!read_gains(kGains, gains, g)) return Status::kInvalidParameter;
  p_ = platform;
  k_x_ = g[0];
  k_y_ = g[1];
  k_th_ = g[2];
  kp_ = g[3];
  ki_ = g[4];
  v_ff_ = g[5];
  reset();
  return Status::kOk;
}

void KanayamaLaw::reset() noexcept {
  integral_.setZero();
  speed_error_.setZero();
  feedforward_Nm_.setZero();
  alpha_.setZero();
  last_alpha_.setZero();
  have_last_alpha_ = false;
  lyapunov_ = 0.0;
}

Status KanayamaLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                            Eigen::Vector2d* torque_Nm) noexcept {
  dt_s_ = dt_s;
  const Eigen::Vector3d e = tracking_error(state.pose_P, ref.pose);
  const double v_r = ref.eta.x();
  const double w_r = ref.eta.y();

  // kinematic law: commanded body speeds
  alpha_.x() = v_r * std::cos(e.z()) + k_x_ * e.x();
  alpha_.y() = w_r + v_r * (k_y_ * e.y() + k_th_ * std::sin(e.z()));
  lyapunov_ =
      0.5 * (e.x() * e.x() + e.y() * e.y()) + (k_y_ > 0.0 ? (1.0 - std::cos(e.z())) / k_y_ : 0.0);

  // feedforward: no-slip inertia times the commanded acceleration (finite difference)
  Eigen::Vector2d alpha_dot = Eigen::Vector2d::Zero();
  if (have_last_alpha_ && dt_s > 0.0) alpha_dot = (alpha_ - last_alpha_) / dt_s;
  last_alpha_ = alpha_;
  have_last_alpha_ = true;
  const double m_eff = p_.m_kg + 2.0 * p_.I_w_kgm2 / (p_.r_m * p_.r_m);
  const double d2 = p_.d_m * p_.d_m;
  const double j_eff = p_.I_kgm2 + (p_.m_kg - 4.0 * p_.m_w_kg) * d2 +
                       2.0 * (p_.R_m / p_.r_m) * (p_.R_m / p_.r_m) * p_.I_w_kgm2;
  const double force = m_eff * alpha_dot.x();
  const double moment = j_eff * alpha_dot.y();
  feedforward_Nm_ =
      v_ff_ * 0.5 * p_.r_m * Eigen::Vector2d(force + moment / p_.R_m, force - moment / p_.R_m);

  // wheel-speed servos
  const Eigen::Vector2d w_ref = wheel_speeds_radps(p_, alpha_);
  speed_error_ = w_ref - state.wheel_speed_radps;
  integral_ += speed_error_ * dt_s;
  *torque_Nm = feedforward_Nm_ + kp_ * speed_error_ + ki_ * integral_;
  return Status::kOk;
}

void KanayamaLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  // anti-windup: back-calculate the integrator so the servo output equals what was applied
  if (ki_ <= 0.0) return;
  for (int i = 0; i < 2; ++i) {
    const double wanted = feedforward_Nm_[i] + kp_ * speed_error_[i] + ki_ * integral_[i];
    if (std::abs(wanted - applied_Nm[i]) > 1e-12) {
      integral_[i] = (applied_Nm[i] - feedforward_Nm_[i] - kp_ * speed_error_[i]) / ki_;
    }
  }
}

}  // namespace wheeltwin::control
