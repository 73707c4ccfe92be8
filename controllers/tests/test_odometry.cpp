// Dead reckoning against an exactly known motion: a circle driven at constant wheel speeds,
// sampled at 200 Hz, with and without a gap in the accepted periods.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/control/odometry.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;

namespace {

constexpr double kDt = 0.005;
constexpr double kV = 0.5, kW = 0.5;  // 1 m radius [m/s, rad/s]

wc::PlatformParams platform() {
  wc::PlatformParams p;
  p.r_m = 0.17;
  p.R_m = 0.27;
  return p;
}

// the encoders and AHRS at time t on the circle from the origin, heading 0
wc::Measurements circle_at(double t) {
  const wc::PlatformParams p = platform();
  wc::Measurements m;
  m.t_s = t;
  m.wheel_speed_radps = wc::wheel_speeds_radps(p, {kV, kW});
  m.wheel_angle_rad = m.wheel_speed_radps * t;
  m.rpy_rad.z() = kW * t;
  return m;
}

Eigen::Vector2d circle_position(double t) {
  return {kV / kW * std::sin(kW * t), kV / kW * (1.0 - std::cos(kW * t))};
}

}  // namespace

TEST(Odometry, FollowsACircleDrivenAtConstantWheelSpeeds) {
  wc::Odometry odo;
  odo.configure(platform());
  odo.reset(Eigen::Vector3d::Zero(), 0.0);
  for (int k = 1; k <= 400; ++k) odo.update(circle_at(k * kDt));
  // midpoint heading over a 2.5 mrad step: a chord error far below a millimetre
  const Eigen::Vector2d truth = circle_position(2.0);
  EXPECT_WITHIN(odo.state().pose_P.x(), truth.x(), absolute(1e-5));
  EXPECT_WITHIN(odo.state().pose_P.y(), truth.y(), absolute(1e-5));
  EXPECT_WITHIN(odo.state().pose_P.z(), 1.0, absolute(1e-12));
}

TEST(Odometry, AfterAGapTheEncodersCountedMotionIsKept) {
  // 1 s on the circle, 0.05 s with no accepted period (restart), then 1 s more: the distance
  // of the gap comes from the encoder increments, so the estimate stays on the circle (a
  // speed-based restart dropped the gap's 25 mm)
  wc::Odometry odo;
  odo.configure(platform());
  odo.reset(Eigen::Vector3d::Zero(), 0.0);
  int k = 1;
  for (; k <= 200; ++k) odo.update(circle_at(k * kDt));
  k += 10;
  odo.restart((k - 1) * kDt);
  for (; k <= 410; ++k) odo.update(circle_at(k * kDt));
  const Eigen::Vector2d truth = circle_position(410 * kDt);
  // the gap's chord uses its midpoint heading: 12.5 mrad over 25 mm, well inside 0.2 mm
  EXPECT_WITHIN(odo.state().pose_P.x(), truth.x(), absolute(2e-4));
  EXPECT_WITHIN(odo.state().pose_P.y(), truth.y(), absolute(2e-4));
}
