#include "wheeltwin/control/models/slip_model.hpp"

#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control::models {

Eigen::Vector2d static_normal_loads(const PlatformParams& platform, double caster_wheelbase_m) {
  // lever rule about the drive axle with the whole chair's centre of mass x_G, not the body's d
  const double L = caster_wheelbase_m;
  const double x_G = (platform.m_kg - 2.0 * platform.m_w_kg) * platform.d_m / platform.m_kg;
  const double axle_N = platform.m_kg * platform.g_mps2 * (L - x_G) / L;
  return Eigen::Vector2d::Constant(0.5 * axle_N);
}

SlipModel::SlipModel(const PlatformParams& platform, const lugre::Params& tyre,
                     const Eigen::Vector2d& normal_load_N)
    : p_(platform), tyre_(tyre) {
  J_ = p_.I_kgm2 + (p_.m_kg - 4.0 * p_.m_w_kg) * p_.d_m * p_.d_m;
  md_ = (p_.m_kg - 2.0 * p_.m_w_kg) * p_.d_m;
  M6_ = Eigen::Matrix2d::Identity() / p_.I_w_kgm2;
  set_normal_load_N(normal_load_N);
}

void SlipModel::set_normal_load_N(const Eigen::Vector2d& normal_load_N) noexcept {
  Fn_ = normal_load_N;
  const double c = (tyre_.sigma1_s_per_m + tyre_.sigma2_s_per_m) * p_.r_m;
  const double c_r = Fn_.x() * c, c_l = Fn_.y() * c;
  M3_ << c_r / p_.m_kg, c_l / p_.m_kg, p_.R_m * c_r / J_, -p_.R_m * c_l / J_;
}

Eigen::Vector2d SlipModel::slip_speed(const State& x) const noexcept {
  const Eigen::Vector2d rim_mps = rim_speeds_mps(p_, {x[kSpeed], x[kYawRate]});
  return {p_.r_m * x[kWheelR] - rim_mps.x(), p_.r_m * x[kWheelL] - rim_mps.y()};
}

Eigen::Vector2d SlipModel::lambda(const State& x, const Eigen::Vector2d& theta) const noexcept {
  const Eigen::Vector2d vs = slip_speed(x);
  return {lugre::lambda(tyre_, theta.x(), x[kBristleR], vs.x()),
          lugre::lambda(tyre_, theta.y(), x[kBristleL], vs.y())};
}

Eigen::Vector2d SlipModel::bristle_rate(const State& x,
                                        const Eigen::Vector2d& theta) const noexcept {
  return slip_speed(x) - lambda(x, theta);
}

Eigen::Vector2d SlipModel::friction_force(const State& x,
                                          const Eigen::Vector2d& theta) const noexcept {
  const Eigen::Vector2d vs = slip_speed(x);
  const Eigen::Vector2d zd = bristle_rate(x, theta);
  return {Fn_.x() * lugre::force_per_load(tyre_, x[kBristleR], zd.x(), vs.x()),
          Fn_.y() * lugre::force_per_load(tyre_, x[kBristleL], zd.y(), vs.y())};
}

Eigen::Vector2d SlipModel::eta_dot(const State& x, const Eigen::Vector2d& theta) const noexcept {
  // body: m v' = (m - 2 m_w) d w^2 + F_r + F_l, J w' = -(m - 2 m_w) d w v + R (F_r - F_l)
  const Eigen::Vector2d F = friction_force(x, theta);
  const double w = x[kYawRate], v = x[kSpeed];
  return {(md_ * w * w + F.x() + F.y()) / p_.m_kg, (-md_ * w * v + p_.R_m * (F.x() - F.y())) / J_};
}

Eigen::Vector2d SlipModel::body_rest(const State& x, const Eigen::Vector2d& theta) const noexcept {
  return eta_dot(x, theta) - M3_ * x.head<2>();
}

Eigen::Vector2d SlipModel::wheel_rest(const State& x, const Eigen::Vector2d& theta) const noexcept {
  return -p_.r_m * friction_force(x, theta) / p_.I_w_kgm2;
}

SlipModel::State SlipModel::xdot(const State& x, const Eigen::Vector2d& tau_Nm,
                                 const Eigen::Vector2d& theta) const noexcept {
  const Eigen::Vector2d F = friction_force(x, theta);
  const double w = x[kYawRate], v = x[kSpeed];
  State dx;
  dx.head<2>() = (tau_Nm - p_.r_m * F) / p_.I_w_kgm2;
  dx[kYawRate] = (-md_ * w * v + p_.R_m * (F.x() - F.y())) / J_;
  dx[kSpeed] = (md_ * w * w + F.x() + F.y()) / p_.m_kg;
  dx.tail<2>() = bristle_rate(x, theta);
  return dx;
}

}  // namespace wheeltwin::control::models
