#include "wheeltwin/control/velocity_loops.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control {

const std::array<GainSpec, 9> VelocityLoopsLaw::kGains{{
    {"zeta", 0.7, 0.05, 5.0, "-", "outer-loop damping of the linearised error dynamics"},
    {"b", 20.0, 0.0, 1000.0, "1/m^2", "outer-loop lateral gain factor"},
    {"a_min", 1.0, 0.0, 100.0, "1/s", "floor of the scheduled natural frequency"},
    {"outer_ki_x", 0.3, 0.0, 100.0, "1/s^2", "outer-loop integral gain on e_x"},
    {"outer_ki_y", 0.3, 0.0, 100.0, "1/m^2", "outer-loop integral gain on e_y (times v_r)"},
    {"inner_kp", 60.0, 0.0, 1e4, "N m s/rad", "inner wheel-speed loop proportional gain"},
    {"inner_ki", 600.0, 0.0, 1e5, "N m/rad", "inner wheel-speed loop integral gain"},
    {"inner_loop", 1.0, 0.0, 1.0, "-", "1: inner PI loop; 0: body-speed proportional map"},
    {"k_eta", 8.0, 0.0, 1000.0, "1/s", "body-speed gain when inner_loop = 0"},
}};

Status VelocityLoopsLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> g{};
  if (!read_gains(kGains, gains, g)) return Status::kInvalidParameter;
  p_ = platform;
  model_.emplace(platform);
  zeta_ = g[0];
  b_ = g[1];
  a_min_ = g[2];
  ki_x_ = g[3];
  ki_y_ = g[4];
  inner_.set_gains(g[5], g[6]);
  use_inner_ = g[7] >= 0.5;
  k_eta_ = g[8];
  reset();
  return Status::kOk;
}

void VelocityLoopsLaw::reset() noexcept {
  inner_.reset();
  integral_.setZero();
  alpha_.setZero();
  last_alpha_.setZero();
  last_error_.setZero();
  wanted_Nm_.setZero();
  have_last_alpha_ = false;
  lyapunov_ = 0.0;
}

Status VelocityLoopsLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                                 Eigen::Vector2d* torque_Nm) noexcept {
  if (!model_) return Status::kNotReady;
  dt_s_ = dt_s;
  const Eigen::Vector3d e = tracking_error(state.pose_P, ref.pose);
  const double v_r = ref.eta.x();
  const double w_r = ref.eta.y();

  // outer loop: scheduled gains, then PI on e_x and e_th
  const double a = std::max(std::sqrt(w_r * w_r + b_ * v_r * v_r), a_min_);
  const double k1 = 2.0 * zeta_ * a;
  const double sinc = std::abs(e.z()) > 1e-9 ? std::sin(e.z()) / e.z() : 1.0;
  integral_ += Eigen::Vector2d(e.x(), e.y()) * dt_s;
  last_error_ = {e.x(), e.y()};
  alpha_.x() = v_r * std::cos(e.z()) + k1 * e.x() + ki_x_ * integral_.x();
  alpha_.y() = w_r + v_r * (b_ * sinc * e.y() + ki_y_ * integral_.y()) + k1 * e.z();
  lyapunov_ = 0.5 * (e.x() * e.x() + e.y() * e.y()) + (1.0 - std::cos(e.z()));

  // feedforward: no-slip computed torque for the commanded acceleration
  Eigen::Vector2d alpha_dot = Eigen::Vector2d::Zero();
  if (have_last_alpha_ && dt_s > 0.0) alpha_dot = (alpha_ - last_alpha_) / dt_s;
  last_alpha_ = alpha_;
  have_last_alpha_ = true;
  const Eigen::Vector2d ff = model_->torque_for(state.eta, alpha_dot);

  // inner loop on wheel speeds, or the body-speed map without it
  if (use_inner_) {
    const Eigen::Vector2d w_ref = wheel_speeds_radps(p_, alpha_);
    wanted_Nm_ = inner_.compute(w_ref, state.wheel_speed_radps, ff, dt_s);
  } else {
    wanted_Nm_ = ff + model_->Bbar_inverse() * (model_->Mbar() * (k_eta_ * (alpha_ - state.eta)));
  }
  *torque_Nm = wanted_Nm_;
  return Status::kOk;
}

void VelocityLoopsLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  // saturation: inner back-calculation, and the outer integrators take this step back
  const bool clipped =
      use_inner_ ? inner_.on_applied(applied_Nm) : (wanted_Nm_ - applied_Nm).norm() > 1e-12;
  if (clipped) integral_ -= last_error_ * dt_s_;
}

}  // namespace wheeltwin::control
