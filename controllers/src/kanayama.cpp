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
  model_ = models::NoSlipModel(platform);
  k_x_ = g[0];
  k_y_ = g[1];
  k_th_ = g[2];
  servo_.set_gains(g[3], g[4]);
  v_ff_ = g[5];
  reset();
  return Status::kOk;
}

void KanayamaLaw::reset() noexcept {
  servo_.reset();
  alpha_.setZero();
  last_alpha_.setZero();
  have_last_alpha_ = false;
  lyapunov_ = 0.0;
}

Status KanayamaLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                            Eigen::Vector2d* torque_Nm) noexcept {
  const Eigen::Vector3d e = tracking_error(state.pose_P, ref.pose);
  const double v_r = ref.eta.x();
  const double w_r = ref.eta.y();

  // kinematic law: commanded body speeds
  alpha_.x() = v_r * std::cos(e.z()) + k_x_ * e.x();
  alpha_.y() = w_r + v_r * (k_y_ * e.y() + k_th_ * std::sin(e.z()));
  lyapunov_ =
      0.5 * (e.x() * e.x() + e.y() * e.y()) + (k_y_ > 0.0 ? (1.0 - std::cos(e.z())) / k_y_ : 0.0);

  // feedforward: no-slip inertia (Mbar) times the commanded acceleration (finite difference)
  Eigen::Vector2d alpha_dot = Eigen::Vector2d::Zero();
  if (have_last_alpha_ && dt_s > 0.0) alpha_dot = (alpha_ - last_alpha_) / dt_s;
  last_alpha_ = alpha_;
  have_last_alpha_ = true;
  const Eigen::Matrix2d& inertia = model_.Mbar();
  const Eigen::Vector2d feedforward_Nm =
      v_ff_ * wheel_torques_Nm(p_, inertia(0, 0) * alpha_dot.x(), inertia(1, 1) * alpha_dot.y());

  // wheel-speed servos
  *torque_Nm =
      servo_.compute(wheel_speeds_radps(p_, alpha_), state.wheel_speed_radps, feedforward_Nm, dt_s);
  return Status::kOk;
}

void KanayamaLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  // anti-windup: the servos' integrators are back-calculated to what was applied
  servo_.on_applied(applied_Nm);
}

}  // namespace wheeltwin::control
