// Reduced plants: no-slip, slip and single-wheel models and the plant simulator.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/models/single_wheel_model.hpp"
#include "wheeltwin/control/models/slip_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using namespace wheeltwin::control;
using namespace wheeltwin::control::models;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;
using wheeltwin::testing::Tolerance;

TEST(NoSlipModel, ComputedTorqueInvertsTheDynamics) {
  const NoSlipModel model(example_platform());
  const Eigen::Vector2d eta(0.8, -0.4), acc(0.3, 1.2);
  const Eigen::Vector2d tau = model.torque_for(eta, acc);
  const Eigen::Vector2d back = model.eta_dot(eta, tau);
  EXPECT_WITHIN(back.x(), acc.x(), absolute(1e-12));
  EXPECT_WITHIN(back.y(), acc.y(), absolute(1e-12));
}

TEST(NoSlipModel, SymmetricTorquesGiveNoYawFromRest) {
  const NoSlipModel model(example_platform());
  const Eigen::Vector2d a = model.eta_dot({0.5, 0.0}, {15.0, 15.0});
  // symmetric torques: no yaw acceleration, up to rounding (aarch64 gives -5.7e-17)
  EXPECT_WITHIN(a.y(), 0.0, absolute(1e-12));
  const PlatformParams p = example_platform();
  EXPECT_WITHIN(a.x(), 30.0 / p.r_m / (p.m_kg + 2.0 * p.I_w_kgm2 / (p.r_m * p.r_m)),
                relative(1e-14));
}

TEST(NoSlipModel, PowerBalanceHoldsBecauseCoriolisIsSkew) {
  // dE/dt = eta' Mbar eta_dot = eta' Bbar tau: the Coriolis matrix does no work
  const NoSlipModel model(example_platform());
  const Eigen::Vector2d eta(1.1, 0.7), tau(12.0, -4.0);
  const double power = eta.dot(model.Mbar() * model.eta_dot(eta, tau));
  EXPECT_WITHIN(power, eta.dot(model.Bbar() * tau), relative(1e-12));
}

TEST(SlipModel, M3IsTheWheelSpeedJacobianOfTheBodyAcceleration) {
  // with relaxed bristles lambda = 0, so eta' is affine in the wheel speeds
  const PlatformParams p = example_platform();
  const SlipModel model(p, example_tyre(), static_normal_loads(p, 0.45));
  SlipModel::State x;
  x << 6.0, 5.0, 0.3, 0.9, 0.0, 0.0;
  const Eigen::Vector2d theta(1.0, 2.0);
  for (int j = 0; j < 2; ++j) {
    SlipModel::State xp = x;
    xp[j] += 0.01;
    const Eigen::Vector2d col = (model.eta_dot(xp, theta) - model.eta_dot(x, theta)) / 0.01;
    EXPECT_WITHIN(col.x(), model.M3()(0, j), relative(1e-9));
    EXPECT_WITHIN(col.y(), model.M3()(1, j), relative(1e-9));
  }
  const Eigen::Vector2d rebuilt = model.body_rest(x, theta) + model.M3() * x.head<2>();
  EXPECT_WITHIN(rebuilt.x(), model.eta_dot(x, theta).x(), absolute(1e-12));
  const SlipModel::State dx = model.xdot(x, {3.0, -2.0}, theta);
  const Eigen::Vector2d wheel =
      model.wheel_rest(x, theta) + model.M6() * Eigen::Vector2d(3.0, -2.0);
  EXPECT_WITHIN(dx[0], wheel.x(), absolute(1e-12));
  EXPECT_WITHIN(dx[1], wheel.y(), absolute(1e-12));
}

TEST(SlipModel, StaticLoadsCarryTheAxleShareOfTheWeight) {
  const PlatformParams p = example_platform();
  const Eigen::Vector2d Fn = static_normal_loads(p, 0.45);
  // lever rule with the whole chair's centre of mass: the drive wheels' mass sits on the axle
  const double x_G = (p.m_kg - 2.0 * p.m_w_kg) * p.d_m / p.m_kg;
  EXPECT_WITHIN(Fn.sum(), p.m_kg * p.g_mps2 * (0.45 - x_G) / 0.45, relative(1e-14));
  EXPECT_EQ(Fn.x(), Fn.y());
}

TEST(SlipModel, GentleTorqueOnDryRoadFollowsTheNoSlipModel) {
  // a stiff dry tyre under small torque barely slips: both plants give the same speeds
  const PlatformParams p = example_platform();
  PlantOptions slip_opt;
  slip_opt.kind = PlantKind::kSlip;
  PlantSimulator slip(p, slip_opt), no_slip(p, PlantOptions{});
  slip.reset({0, 0, 0});
  no_slip.reset({0, 0, 0});
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d tau(8.0, 5.0);
    slip.advance(tau, 0.005);
    no_slip.advance(tau, 0.005);
  }
  EXPECT_WITHIN(slip.eta().x(), no_slip.eta().x(), (Tolerance{1e-3, 0.01}));
  EXPECT_WITHIN(slip.eta().y(), no_slip.eta().y(), (Tolerance{1e-3, 0.01}));
}

TEST(SingleWheelModel, SlidingWheelPushesWithHalfTheFrictionOnThetaTwo) {
  // a torque far above what the road can carry spins the wheel up; the force on the mass
  // tends to F_n h(v_s) / theta + F_n sigma2 v_s
  SingleWheelModel::Params sp;
  sp.theta = 2.0;
  sp.J_kgm2 = 2.0;  // a heavy wheel: the slip grows slowly, so the bristle stays near steady
  const SingleWheelModel model(sp);
  SingleWheelModel::State x = SingleWheelModel::State::Zero();
  for (int k = 0; k < 10000; ++k) x = model.rk4_step(x, 200.0, 1e-4);
  const double vs = model.slip_speed(x);
  ASSERT_GT(vs, 1.0);
  const double expected = sp.normal_load_N * lugre::steady_force_per_load(sp.tyre, 2.0, vs);
  // 5 %: the slip still accelerates, so the bristle lags its steady value a little
  EXPECT_WITHIN(model.friction_force(x), expected, relative(0.05));
}

TEST(PlantSimulator, CoastsStraightAtConstantSpeedWithoutTorque) {
  const PlatformParams p = example_platform();
  for (PlantKind kind : {PlantKind::kNoSlip, PlantKind::kSlip}) {
    PlantOptions opt;
    opt.kind = kind;
    PlantSimulator sim(p, opt);
    sim.reset({1.0, 2.0, 0.5}, {0.8, 0.0});
    for (int k = 0; k < 100; ++k) sim.advance({0.0, 0.0}, 0.01);
    EXPECT_WITHIN(sim.t_s(), 1.0, absolute(1e-12));
    EXPECT_WITHIN(sim.pose_P().x(), 1.0 + 0.8 * std::cos(0.5), absolute(1e-9));
    EXPECT_WITHIN(sim.pose_P().y(), 2.0 + 0.8 * std::sin(0.5), absolute(1e-9));
    const Measurements m = sim.measurements();
    EXPECT_WITHIN(m.wheel_angle_rad.x(), 0.8 / p.r_m, absolute(1e-9));
    EXPECT_WITHIN(m.wheel_speed_radps.y(), 0.8 / p.r_m, absolute(1e-9));
    EXPECT_WITHIN(m.rpy_rad.z(), 0.0, absolute(1e-12));
    EXPECT_WITHIN(m.accel_body_mps2.x(), 0.0, absolute(1e-9));
  }
}

TEST(PlantSimulator, MeasurementsMatchTheStateInATurn) {
  const PlatformParams p = example_platform();
  PlantSimulator sim(p, PlantOptions{});
  sim.reset({0.0, 0.0, 1.0}, {0.5, 0.4});
  const Eigen::Vector2d tau(10.0, -2.0);
  sim.advance(tau, 0.5);
  const Measurements m = sim.measurements();
  const Oracle o = sim.oracle();
  EXPECT_WITHIN(m.rpy_rad.z(), o.pose_P.z() - 1.0, absolute(1e-12));
  EXPECT_WITHIN(m.gyro_body_radps.z(), o.eta.y(), absolute(1e-12));
  const Eigen::Vector2d acc = sim.no_slip_model().eta_dot(o.eta, tau);
  EXPECT_WITHIN(m.accel_body_mps2.x(), acc.x(), absolute(1e-12));
  EXPECT_WITHIN(m.wheel_speed_radps.x(), (o.eta.x() + p.R_m * o.eta.y()) / p.r_m, absolute(1e-12));
}

TEST(PlantSimulator, MismatchScalesTheBodyMassAndInertiaOnly) {
  const PlatformParams p = example_platform();
  PlantOptions opt;
  opt.mass_scale = 1.3;
  opt.inertia_scale = 0.7;
  const PlantSimulator sim(p, opt);
  EXPECT_WITHIN(sim.plant_params().m_kg - 2.0 * p.m_w_kg, 1.3 * (p.m_kg - 2.0 * p.m_w_kg),
                relative(1e-14));
  EXPECT_WITHIN(sim.plant_params().I_kgm2, 0.7 * p.I_kgm2, relative(1e-14));
  EXPECT_EQ(sim.plant_params().I_w_kgm2, p.I_w_kgm2);
}

TEST(PlantSimulator, ClosedLoopHarnessRunsEachPeriodOnce) {
  const PlatformParams p = example_platform();
  LoopConfig cfg;
  cfg.platform = p;
  cfg.state_source = StateSource::kOracle;
  ControlLoop loop;
  ASSERT_EQ(loop.configure(cfg, "kanayama", GainSet{}), Status::kOk);
  PlantSimulator sim(p, PlantOptions{});
  sim.reset({0.0, 0.0, 0.0});
  ASSERT_EQ(loop.reset({0.0, 0.0, 0.0}, 0.0), Status::kOk);
  const ConstantSpeedTrajectory ref({0.0, 0.0, 0.0}, 0.5, 0.0);
  int calls = 0;
  const ClosedLoopResult res = run_closed_loop(
      loop, ref, sim, 2.0,
      [&](double, const Reference&, const Command&, const PlantSimulator&) { ++calls; });
  EXPECT_EQ(res.steps, 400);
  EXPECT_EQ(calls, 400);
  EXPECT_EQ(res.error_steps, 0);
  EXPECT_WITHIN(sim.t_s(), 2.0, absolute(1e-9));
  EXPECT_WITHIN(sim.pose_P().x(), 1.0, absolute(0.1));
}

TEST(PlantSimulator, StaysFiniteWhileAWheelSpinsOnASlipperyRoad) {
  // 300 N m on theta = 2: the wheels spin far past the road's grip, the tyre becomes stiff
  // and the simulator shortens its steps; the friction stays below the sliding bound
  const PlatformParams p = example_platform();
  PlantOptions opt;
  opt.kind = PlantKind::kSlip;
  opt.theta = {2.0, 2.0};
  PlantSimulator sim(p, opt);
  sim.reset({0.0, 0.0, 0.0});
  for (int k = 0; k < 200; ++k) sim.advance({300.0, 300.0}, 0.005);
  const SlipModel::State x = sim.slip_state();
  ASSERT_TRUE(x.allFinite());
  const Eigen::Vector2d vs = sim.slip_model().slip_speed(x);
  EXPECT_GT(vs.minCoeff(), 10.0);
  const Eigen::Vector2d F = sim.slip_model().friction_force(x, opt.theta);
  const double bound =
      sim.slip_model().normal_load_N().x() * lugre::steady_force_per_load(opt.tyre, 2.0, vs.x());
  EXPECT_WITHIN(F.x(), bound, relative(0.02));
}
