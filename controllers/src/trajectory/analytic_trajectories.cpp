#include <cmath>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"

namespace wheeltwin::control {

ConstantSpeedTrajectory::ConstantSpeedTrajectory(const Eigen::Vector3d& start_pose, double v_mps,
                                                 double w_radps)
    : start_(start_pose), v_(v_mps), w_(w_radps) {}

Reference ConstantSpeedTrajectory::at(double t_s) const noexcept {
  Reference r;
  const double th0 = start_.z();
  const double th = th0 + w_ * t_s;
  // closed-form unicycle integration; the straight line is the limit w -> 0
  if (std::abs(w_) > 1e-12) {
    r.pose.x() = start_.x() + v_ / w_ * (std::sin(th) - std::sin(th0));
    r.pose.y() = start_.y() - v_ / w_ * (std::cos(th) - std::cos(th0));
  } else {
    r.pose.x() = start_.x() + v_ * t_s * std::cos(th0);
    r.pose.y() = start_.y() + v_ * t_s * std::sin(th0);
  }
  r.pose.z() = th;
  r.eta = {v_, w_};
  return r;
}

LissajousTrajectory::Params LissajousTrajectory::circle(double cx_m, double cy_m, double radius_m,
                                                        double v_mps, double phase_rad, bool ccw) {
  const double rate = (ccw ? 1.0 : -1.0) * v_mps / radius_m;
  Params p;
  p.x0_m = cx_m;
  p.y0_m = cy_m;
  p.A_m = radius_m;
  p.a_radps = rate;
  p.p_rad = phase_rad + M_PI / 2.0;
  p.B_m = radius_m;
  p.b_radps = rate;
  p.q_rad = phase_rad;
  return p;
}

Reference LissajousTrajectory::at(double t_s) const noexcept {
  // derivatives of x = A sin(a t + p) up to the fourth
  const double ax = p_.a_radps * t_s + p_.p_rad;
  const double by = p_.b_radps * t_s + p_.q_rad;
  const double a = p_.a_radps, b = p_.b_radps;
  const double sx = std::sin(ax), cx = std::cos(ax), sy = std::sin(by), cy = std::cos(by);
  const double x = p_.x0_m + p_.A_m * sx, y = p_.y0_m + p_.B_m * sy;
  const double x1 = p_.A_m * a * cx, y1 = p_.B_m * b * cy;
  const double x2 = -p_.A_m * a * a * sx, y2 = -p_.B_m * b * b * sy;
  const double x3 = -p_.A_m * a * a * a * cx, y3 = -p_.B_m * b * b * b * cy;
  const double x4 = p_.A_m * a * a * a * a * sx, y4 = p_.B_m * b * b * b * b * sy;

  // speed, heading on the tangent, yaw rate = curvature x speed, and their derivatives
  Reference r;
  const double D = x1 * x1 + y1 * y1;  // v^2
  const double v = std::sqrt(D);
  r.pose = {x, y, D > 1e-18 ? std::atan2(y1, x1) : std::atan2(y2, x2)};
  if (D <= 1e-18) return r;
  const double P = x1 * x2 + y1 * y2;  // v v_dot
  const double P1 = x2 * x2 + x1 * x3 + y2 * y2 + y1 * y3;
  const double N = x1 * y2 - y1 * x2;  // w v^2
  const double N1 = x1 * y3 - y1 * x3;
  const double N2 = x2 * y3 + x1 * y4 - y2 * x3 - y1 * x4;
  const double D1 = 2.0 * P, D2 = 2.0 * P1;
  const double v1 = P / v;
  const double v2 = (P1 * v - P * v1) / D;
  const double w = N / D;
  const double w1 = N1 / D - N * D1 / (D * D);
  const double w2 =
      N2 / D - 2.0 * N1 * D1 / (D * D) - N * D2 / (D * D) + 2.0 * N * D1 * D1 / (D * D * D);
  r.eta = {v, w};
  r.eta_dot = {v1, w1};
  r.eta_ddot = {v2, w2};
  return r;
}

Reference HoldPoseTrajectory::at(double) const noexcept {
  Reference r;
  r.pose = pose_;
  return r;
}

}  // namespace wheeltwin::control
