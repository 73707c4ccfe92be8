// Master-slave velocity loops: the inner wheel-speed PI rejects drivetrain friction
// (Coulomb + viscous torque added to the plant), which the same outer law without the
// inner loop cannot; anti-windup keeps the integrators at what the actuator delivered.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/control/velocity_loops.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

namespace {

constexpr double kRate = 200.0;

// gearbox friction at the wheel: Coulomb 6 N m (smoothed within 0.02 rad/s), viscous 2 N m s/rad
Eigen::Vector2d drivetrain_friction_Nm(const Eigen::Vector2d& w_radps) {
  Eigen::Vector2d f;
  for (int i = 0; i < 2; ++i) f[i] = 6.0 * std::tanh(w_radps[i] / 0.02) + 2.0 * w_radps[i];
  return f;
}

struct Tracking {
  double rms_position_m = 0.0;
  double max_position_m = 0.0;
  double rms_speed_mps = 0.0;
};

// closed loop on the no-slip plant with the friction torque subtracted from the command
Tracking run(double inner_loop, double friction_scale, const wc::ReferenceTrajectory& traj,
             const Eigen::Vector3d& start, double duration_s) {
  const wc::PlatformParams p = wc::models::example_platform();
  wc::LoopConfig cfg;
  cfg.platform = p;
  cfg.rate_hz = kRate;
  wc::GainSet gains;
  gains.set("inner_loop", inner_loop);
  wc::ControlLoop loop;
  EXPECT_EQ(loop.configure(cfg, wc::VelocityLoopsLaw::kName, gains), wc::Status::kOk);
  wc::models::PlantSimulator plant(p, wc::models::PlantOptions{});
  plant.reset(start);
  EXPECT_EQ(loop.reset(start, 0.0), wc::Status::kOk);
  Tracking out;
  double sum_p = 0.0, sum_v = 0.0;
  int n = 0;
  const int steps = static_cast<int>(duration_s * kRate);
  for (int k = 0; k < steps; ++k) {
    const wc::Reference ref = traj.at(plant.t_s());
    const wc::Oracle o = plant.oracle();
    const wc::Command cmd = loop.step(plant.measurements(), &o, ref);
    EXPECT_TRUE(wc::is_usable(cmd.status)) << "step " << k;
    // score the second half: after the start transient
    if (k >= steps / 2) {
      const Eigen::Vector3d e = wc::tracking_error(plant.pose_P(), ref.pose);
      const double ep = std::hypot(e.x(), e.y());
      sum_p += ep * ep;
      out.max_position_m = std::max(out.max_position_m, ep);
      const double ev = plant.eta().x() - ref.eta.x();
      sum_v += ev * ev;
      ++n;
    }
    const Eigen::Vector2d friction =
        friction_scale * drivetrain_friction_Nm(plant.wheel_speed_radps());
    plant.advance(cmd.torque_Nm - friction, 1.0 / kRate);
  }
  out.rms_position_m = std::sqrt(sum_p / n);
  out.rms_speed_mps = std::sqrt(sum_v / n);
  return out;
}

}  // namespace

TEST(VelocityLoops, InnerLoopRejectsDrivetrainFrictionOnACircle) {
  // E9.2-like: 0.4 m/s on a 2 m radius circle, starting 0.2 m off the reference
  const wc::ConstantSpeedTrajectory circle(Eigen::Vector3d::Zero(), 0.4, 0.2);
  const Eigen::Vector3d start(0.0, 0.2, 0.0);
  const Tracking with = run(1.0, 1.0, circle, start, 20.0);
  const Tracking without = run(0.0, 1.0, circle, start, 20.0);
  std::printf(
      "circle with friction: inner loop rms %.4f m (max %.4f), speed rms %.4f m/s; "
      "without rms %.4f m (max %.4f), speed rms %.4f m/s\n",
      with.rms_position_m, with.max_position_m, with.rms_speed_mps, without.rms_position_m,
      without.max_position_m, without.rms_speed_mps);
  EXPECT_LT(with.max_position_m, 0.005);
  EXPECT_LT(with.rms_position_m, 0.5 * without.rms_position_m);
}

TEST(VelocityLoops, InnerLoopReachesTheRealChairSpeedDespiteFriction) {
  // E9.1: 0.2 m/s straight from rest; the dissertation reports 0.04 m/s max error
  const wc::ConstantSpeedTrajectory line(Eigen::Vector3d::Zero(), 0.2, 0.0);
  const Tracking with = run(1.0, 1.0, line, Eigen::Vector3d::Zero(), 10.0);
  const Tracking without = run(0.0, 1.0, line, Eigen::Vector3d::Zero(), 10.0);
  std::printf(
      "line with friction: inner loop speed rms %.5f m/s, pos rms %.4f m; without "
      "speed rms %.5f m/s, pos rms %.4f m\n",
      with.rms_speed_mps, with.rms_position_m, without.rms_speed_mps, without.rms_position_m);
  EXPECT_LT(with.rms_speed_mps, 0.002);
  EXPECT_LT(with.max_position_m, 0.005);
  EXPECT_LT(with.rms_speed_mps, 0.2 * without.rms_speed_mps);
  EXPECT_LT(with.rms_position_m, 0.2 * without.rms_position_m);
}

TEST(VelocityLoops, WithoutFrictionBothVariantsTrack) {
  // the comparison is fair: without friction the body-speed map also tracks
  const wc::ConstantSpeedTrajectory circle(Eigen::Vector3d::Zero(), 0.4, 0.2);
  const Tracking without = run(0.0, 0.0, circle, Eigen::Vector3d(0.0, 0.2, 0.0), 20.0);
  EXPECT_LT(without.max_position_m, 0.01);
}

TEST(WheelSpeedPi, BackCalculationHoldsTheIntegratorAtTheAppliedTorque) {
  wc::WheelSpeedPi pi;
  const double kp = 10.0, ki = 100.0, dt = 0.005, limit = 5.0;
  pi.set_gains(kp, ki);
  pi.reset();
  const Eigen::Vector2d ref(2.0, -2.0), w(0.0, 0.0), ff(0.0, 0.0);
  // saturated for 1 s: the wanted torque exceeds the limit at once
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d tau = pi.compute(ref, w, ff, dt);
    EXPECT_TRUE(pi.on_applied(tau.cwiseMax(-limit).cwiseMin(limit)));
  }
  // the error reverses: the output is limit + kp e + ki e dt (no wound-up integral)
  const Eigen::Vector2d back(-0.1, 0.1);
  const Eigen::Vector2d tau = pi.compute(back, w, ff, dt);
  // integral after back-calculation: (limit - kp * 2) / ki, then + e dt
  const double integral = (limit - kp * 2.0) / ki + (-0.1) * dt;
  EXPECT_WITHIN(tau.x(), kp * -0.1 + ki * integral, absolute(1e-12));
  EXPECT_WITHIN(tau.y(), -tau.x(), absolute(1e-12));
  EXPECT_LT(tau.x(), 0.0);  // a wound-up integrator (2 * 1 s * 100) would still push +
}

TEST(VelocityLoops, RejectsGainsOutOfRange) {
  wc::VelocityLoopsLaw law;
  wc::GainSet g;
  g.set("zeta", -1.0);
  EXPECT_EQ(law.configure(wc::models::example_platform(), g), wc::Status::kInvalidParameter);
}
