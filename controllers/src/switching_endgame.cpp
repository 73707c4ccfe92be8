#include "wheeltwin/control/switching_endgame.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control {

const std::array<GainSpec, 16> SwitchingEndgameLaw::kGains{{
    {"gamma", 0.5, 0.0, 10.0, "1/s", "polar law speed gain"},
    {"k_alpha", 1.5, 0.0, 20.0, "1/s", "polar law heading-to-goal gain"},
    {"h", 1.5, 0.0, 20.0, "-", "polar law goal-heading weight"},
    {"e_lim", 0.08, 0.001, 5.0, "m", "commutation ellipse: distance semi-axis"},
    {"v_lim", 0.08, 0.001, 5.0, "m/s", "commutation ellipse: speed semi-axis"},
    {"exit_factor", 1.5, 1.0, 10.0, "-", "hysteresis: leave the end-game beyond this ellipse"},
    {"kp_x", 400.0, 0.0, 1e5, "N/m", "end-game PID: longitudinal proportional gain"},
    {"ki_x", 200.0, 0.0, 1e5, "N/(m s)", "end-game PID: longitudinal integral gain"},
    {"kd_x", 350.0, 0.0, 1e5, "N s/m", "end-game PID: longitudinal damping"},
    {"kp_th", 40.0, 0.0, 1e5, "N m/rad", "end-game PID: heading proportional gain"},
    {"ki_th", 20.0, 0.0, 1e5, "N m/(rad s)", "end-game PID: heading integral gain"},
    {"kd_th", 45.0, 0.0, 1e5, "N m s/rad", "end-game PID: heading damping"},
    {"servo_kp", 60.0, 0.0, 1e4, "N m s/rad", "wheel-speed servo proportional gain"},
    {"servo_ki", 300.0, 0.0, 1e5, "N m/rad", "wheel-speed servo integral gain"},
    {"v_max", 0.4, 0.01, 5.0, "m/s", "polar law speed bound (common scaling of v and w)"},
    {"w_max", 0.6, 0.01, 10.0, "rad/s", "polar law yaw-rate bound (common scaling of v and w)"},
}};

Status SwitchingEndgameLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> g{};
  if (!read_gains(kGains, gains, g)) return Status::kInvalidParameter;
  p_ = platform;
  model_.emplace(platform);
  gamma_ = g[0];
  k_alpha_ = g[1];
  h_ = g[2];
  e_lim_ = g[3];
  v_lim_ = g[4];
  exit_factor_ = g[5];
  kp_x_ = g[6];
  ki_x_ = g[7];
  kd_x_ = g[8];
  kp_th_ = g[9];
  ki_th_ = g[10];
  kd_th_ = g[11];
  servo_.set_gains(g[12], g[13]);
  v_max_ = g[14];
  w_max_ = g[15];
  reset();
  return Status::kOk;
}

void SwitchingEndgameLaw::reset() noexcept {
  servo_.reset();
  endgame_ = false;
  entries_ = 0;
  integral_.setZero();
  last_error_.setZero();
  wanted_Nm_.setZero();
  last_cmd_.setZero();
  have_last_cmd_ = false;
  lyapunov_ = 0.0;
}

Eigen::Vector2d SwitchingEndgameLaw::large_displacement(const PlantState& state,
                                                        const Eigen::Vector3d& goal,
                                                        double dt_s) noexcept {
  // polar coordinates of the goal seen from P
  const double dx = goal.x() - state.pose_P.x();
  const double dy = goal.y() - state.pose_P.y();
  const double e = std::hypot(dx, dy);
  const double psi = e > 1e-12 ? std::atan2(dy, dx) : goal.z();
  const double alpha = wrap_angle(psi - state.pose_P.z());
  const double theta = wrap_angle(psi - goal.z());
  const double sinc = std::abs(alpha) > 1e-9 ? std::sin(alpha) / alpha : 1.0;

  // Aicardi et al. (1995)
  Eigen::Vector2d cmd(gamma_ * std::cos(alpha) * e,
                      k_alpha_ * alpha + gamma_ * std::cos(alpha) * sinc * (alpha + h_ * theta));
  lyapunov_ = 0.5 * (e * e + alpha * alpha + h_ * theta * theta);

  // speed bounds by one common factor: a time scaling, so the path and the sign of V' stay
  const double scale = std::min({1.0, v_max_ / std::max(std::abs(cmd.x()), 1e-12),
                                 w_max_ / std::max(std::abs(cmd.y()), 1e-12)});
  cmd *= scale;

  // wheel-speed servos with the no-slip inertia feedforward of the commanded acceleration
  Eigen::Vector2d cmd_dot = Eigen::Vector2d::Zero();
  if (have_last_cmd_ && dt_s > 0.0) cmd_dot = (cmd - last_cmd_) / dt_s;
  last_cmd_ = cmd;
  have_last_cmd_ = true;
  const Eigen::Vector2d w_ref = wheel_speeds_radps(p_, cmd);
  return servo_.compute(w_ref, state.wheel_speed_radps, model_->torque_for(state.eta, cmd_dot),
                        dt_s);
}

Eigen::Vector2d SwitchingEndgameLaw::short_displacement(const PlantState& state,
                                                        const Eigen::Vector3d& goal,
                                                        double dt_s) noexcept {
  // PID on the body-frame longitudinal and heading errors, mapped through Bbar^-1
  const Eigen::Vector3d e = tracking_error(state.pose_P, goal);
  last_error_ = {e.x(), e.z()};
  integral_ += last_error_ * dt_s;
  const double force = kp_x_ * e.x() + ki_x_ * integral_.x() - kd_x_ * state.eta.x();
  const double moment = kp_th_ * e.z() + ki_th_ * integral_.y() - kd_th_ * state.eta.y();
  lyapunov_ = 0.5 * (e.x() * e.x() + e.y() * e.y()) + (1.0 - std::cos(e.z()));
  return model_->Bbar_inverse() * Eigen::Vector2d(force, moment);
}

Status SwitchingEndgameLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                                    Eigen::Vector2d* torque_Nm) noexcept {
  if (!model_) return Status::kNotReady;
  dt_s_ = dt_s;
  const Eigen::Vector3d& goal = ref.pose;

  // commutation ellipse with hysteresis
  const double e = std::hypot(goal.x() - state.pose_P.x(), goal.y() - state.pose_P.y());
  const double s =
      (e * e) / (e_lim_ * e_lim_) + (state.eta.x() * state.eta.x()) / (v_lim_ * v_lim_);
  if (!endgame_ && s <= 1.0) {
    endgame_ = true;
    ++entries_;
    integral_.setZero();
  } else if (endgame_ && s > exit_factor_ * exit_factor_) {
    endgame_ = false;
    servo_.reset();
    have_last_cmd_ = false;
  }

  wanted_Nm_ =
      endgame_ ? short_displacement(state, goal, dt_s) : large_displacement(state, goal, dt_s);
  *torque_Nm = wanted_Nm_;
  return Status::kOk;
}

void SwitchingEndgameLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  // anti-windup: servo back-calculation, or the PID integrals take the step back
  if (!endgame_) {
    servo_.on_applied(applied_Nm);
    return;
  }
  if ((wanted_Nm_ - applied_Nm).norm() > 1e-12) integral_ -= last_error_ * dt_s_;
}

}  // namespace wheeltwin::control
