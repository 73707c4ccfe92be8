// Backstepping through body and wheel dynamics with LuGre slip (4.4) on T5.1.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>

#include "test_backstepping_cases.hpp"
#include "wheeltwin/control/backstepping_slip.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using namespace wheeltwin::testing;
namespace ctl = wheeltwin::control;

TEST(BacksteppingSlip, T51ConvergesBelowFiveCentimetresFromEightSeconds) {
  const CaseResult r = run_case(t51_setup("backstepping_slip"), t51_reference());
  std::printf(
      "T5.1 backstepping_slip: max |e_P| %.2e m, max |e_th| %.2e deg after 8 s, "
      "max |tau| %.1f N m\n",
      r.max_position_error_m, r.max_heading_error_deg, r.max_abs_torque_Nm);
  EXPECT_EQ(r.error_steps, 0);
  EXPECT_LT(r.max_position_error_m, 0.05);
}

TEST(BacksteppingSlip, LyapunovFunctionDecreasesAlongT51) {
  const CaseResult r = run_case(t51_setup("backstepping_slip"), t51_reference());
  EXPECT_LE(r.max_lyapunov_rise, 1e-6 * r.V_start);
  EXPECT_LT(r.V_end, 1e-6 * r.V_start);
}

TEST(BacksteppingSlip, DesiredWheelSpeedsGiveTheDesignAcceleration) {
  // step 2 of the design: with the wheels at w_d, the model body acceleration is a_d, and
  // z1' = a_d - alpha' means z1'z1' + cross terms as designed; check eta'(w_d) against a_d
  ctl::SlipBodyStep step;
  const ctl::PlatformParams p = ctl::models::example_platform();
  step.configure(p, ctl::lugre::Params{}, {2.0, 4.0, 3.0}, {5.0, 5.0}, 0.0, 100.0);
  ctl::PlantState s;
  s.pose_P = {0.2, -0.1, 0.3};
  s.eta = {1.2, 0.8};
  s.wheel_speed_radps = {8.5, 6.0};
  s.bristle_m = {0.004, -0.002};
  s.normal_load_N = {600.0, 650.0};
  s.theta = {1.0, 2.0};
  const auto ref = t51_reference();
  const ctl::Reference r = ref.at(1.0);
  ASSERT_EQ(step.update(s, r, 0.005, nullptr), ctl::Status::kOk);
  const ctl::KinematicStep& k = step.kinematic();
  const Eigen::Vector2d a_d = k.alpha_dot + k.cross - Eigen::Vector2d(5.0, 5.0).cwiseProduct(k.z);
  // eta' = body_rest + M3 w at fixed lambda: evaluate with the measured lambda
  const Eigen::Vector2d got =
      step.model().body_rest(step.x(), s.theta) + step.model().M3() * step.w_d();
  EXPECT_WITHIN(got.x(), a_d.x(), absolute(1e-9));
  EXPECT_WITHIN(got.y(), a_d.y(), absolute(1e-9));
  EXPECT_FALSE(step.traction_limited());
}

TEST(BacksteppingSlip, SaturationAwareAllocationMeetsTheBrakingDemandFirst) {
  // M3 of a loaded turn (both wheels drive v, they drive w in opposite senses), a box of
  // reachable wheel speeds, a demand to brake (row v) and to turn hard left (row w)
  Eigen::Matrix2d M;
  M << 2.0, 1.0, 3.0, -1.5;
  const Eigen::Vector2d lo(4.0, 4.0), hi(6.0, 6.0);
  // feasible braking, infeasible turn: row v met exactly, the turn as far as that leaves
  const Eigen::Vector2d b(15.0, 40.0);
  const Eigen::Vector2d w = ctl::SlipBodyStep::allocate(M, b, lo, hi, true);
  EXPECT_WITHIN(M.row(0).dot(w), 15.0, absolute(1e-12));
  // along 2 w0 + w1 = 15 the turn 3 w0 - 1.5 w1 grows with w0 up to w1 = lo: w0 = 5.5
  EXPECT_WITHIN(w.x(), 5.5, absolute(1e-12));
  EXPECT_WITHIN(w.y(), 4.0, absolute(1e-12));
  // the per-wheel clamp of the unclamped solution pushes harder along the travel
  const Eigen::Vector2d clamped = (M.inverse() * b).cwiseMax(lo).cwiseMin(hi);
  EXPECT_GT(M.row(0).dot(clamped), 15.0 + 0.5);
  // braking beyond the box: both wheels at their lowest speeds
  const Eigen::Vector2d w_min = ctl::SlipBodyStep::allocate(M, {5.0, 40.0}, lo, hi, true);
  EXPECT_WITHIN(w_min.x(), 4.0, absolute(1e-12));
  EXPECT_WITHIN(w_min.y(), 4.0, absolute(1e-12));
  // not braking: the turn first (3 w0 - 1.5 w1 = 9 reachable), then row v along it
  const Eigen::Vector2d w_turn = ctl::SlipBodyStep::allocate(M, {15.0, 9.0}, lo, hi, false);
  EXPECT_WITHIN(M.row(1).dot(w_turn), 9.0, absolute(1e-12));
  EXPECT_GE(w_turn.minCoeff(), 4.0);
  EXPECT_LE(w_turn.maxCoeff(), 6.0);
}

TEST(BacksteppingSlip, WheelObserverRecoversATorqueTheModelMissesOnlyWhenCompensating) {
  // a wheel that needs d more torque than the model says: w' = wheel_rest + (tau - d)/I_w;
  // the observer's estimate converges to d (the law then adds it) and stays 0 when off
  const ctl::PlatformParams p = ctl::models::example_platform();
  const double dt = 0.005, d_Nm = 7.5, tau_Nm = 20.0;
  for (const bool on : {true, false}) {
    // a soft tyre keeps this explicit wheel integration stable
    ctl::lugre::Params tyre;
    tyre.sigma1_s_per_m = 0.01;
    tyre.sigma2_s_per_m = 0.0;
    ctl::SlipBodyStep step;
    step.configure(p, tyre, {2.0, 4.0, 3.0}, {5.0, 5.0}, 0.01, 100.0);
    step.set_compensation(on);
    ctl::PlantState s;
    s.eta = {1.0, 0.0};
    s.wheel_speed_radps = Eigen::Vector2d::Constant(1.0 / p.r_m);
    s.bristle_m = {0.001, 0.001};
    s.normal_load_N = {600.0, 600.0};
    s.theta = {1.0, 1.0};
    const auto ref = t51_reference();
    for (int k = 0; k < 400; ++k) {
      ASSERT_EQ(step.update(s, ref.at(k * dt), dt, nullptr), ctl::Status::kOk);
      const Eigen::Vector2d rest = step.model().wheel_rest(step.x(), s.theta);
      const Eigen::Vector2d applied = Eigen::Vector2d::Constant(tau_Nm);
      step.on_applied(applied, applied, Eigen::Vector2d::Constant(40.0));
      s.wheel_speed_radps += dt * (rest + (applied.array() - d_Nm).matrix() / p.I_w_kgm2);
    }
    const double want = on ? -d_Nm : 0.0;
    EXPECT_WITHIN(step.wheel_disturbance_Nm().x(), want, absolute(1e-6));
    EXPECT_WITHIN(step.wheel_disturbance_Nm().y(), want, absolute(1e-6));
  }
}

// the slip-state estimator run beside the oracle loop on T5.1: after the transient (t >= 8 s,
// steady circle) its body speeds and bristles must match the slip plant's; without the
// observer's injection (bandwidth 0) the open-loop bristle model keeps its start-up error
struct EstimatorErrors {
  double eta = 0.0;        // max |eta_hat - eta| after 8 s [m/s or rad/s]
  double bristle_m = 0.0;  // max |z_hat - z| after 8 s [m]
  double z_max_m = 0.0;    // max |z| after 8 s [m]
};

EstimatorErrors estimator_beside_oracle_t51(double observer_bandwidth_radps) {
  const CaseSetup c = t51_setup("backstepping_slip");
  ctl::LoopConfig cfg;
  cfg.platform = ctl::models::example_platform();
  cfg.torque_limit_Nm = c.torque_limit_Nm;
  cfg.torque_rate_limit_Nmps = 1e6;
  cfg.state_source = ctl::StateSource::kOracle;
  ctl::ControlLoop loop;
  EXPECT_EQ(loop.configure(cfg, c.law, c.gains), ctl::Status::kOk);
  ctl::models::PlantSimulator plant(cfg.platform, c.plant);
  plant.reset(c.start_P);
  EXPECT_EQ(loop.reset(c.start_P, 0.0), ctl::Status::kOk);
  ctl::SlipEstimatorConfig ec;
  ec.assumed_theta = 2.0;
  ec.observer_bandwidth_radps = observer_bandwidth_radps;
  ctl::SlipStateEstimator est;
  EXPECT_EQ(est.configure(cfg.platform, *loop.law()->tyre_model(), ec, 200.0), ctl::Status::kOk);
  est.reset(Eigen::Vector2d::Zero());
  const auto ref = t51_reference();
  const double dt = 0.005;
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();
  EstimatorErrors e;
  for (int k = 0; k <= 3200; ++k) {
    const double t = k * dt;
    const ctl::Measurements m = plant.measurements();
    const ctl::Oracle o = plant.oracle();
    ctl::PlantState s;
    est.update(m, tau, k == 0 ? 0.0 : dt, &s);
    if (t >= 8.0) {
      e.eta = std::max(e.eta, (s.eta - o.eta).cwiseAbs().maxCoeff());
      e.bristle_m = std::max(e.bristle_m, (s.bristle_m - o.bristle_m).cwiseAbs().maxCoeff());
      e.z_max_m = std::max(e.z_max_m, o.bristle_m.cwiseAbs().maxCoeff());
    }
    tau = loop.step(m, &o, ref.at(t)).torque_Nm;
    plant.advance(tau, dt);
  }
  return e;
}

TEST(BacksteppingSlip, SlipStateEstimatorMatchesTheSlipPlantOnTheSteadyT51Circle) {
  const EstimatorErrors e = estimator_beside_oracle_t51(20.0);
  const EstimatorErrors open = estimator_beside_oracle_t51(0.0);
  std::printf(
      "T5.1 slip-state estimate after 8 s: |eta err| %.2e, |z err| %.2e m of |z| %.2e m "
      "(open-loop bristle model: %.2e m)\n",
      e.eta, e.bristle_m, e.z_max_m, open.bristle_m);
  EXPECT_LT(e.eta, 1e-5);
  EXPECT_LT(e.bristle_m, 1e-3 * e.z_max_m);
  EXPECT_GT(open.bristle_m, 0.5 * e.z_max_m);
}

TEST(BacksteppingSlip, EstimatedStatesComeFromTheSlipEstimator) {
  // estimated states: loads from the static split, theta as assumed, bristles observed
  ctl::LoopConfig cfg;
  cfg.platform = ctl::models::example_platform();
  cfg.slip_estimator.assumed_theta = 1.5;
  ctl::ControlLoop loop;
  ASSERT_EQ(loop.configure(cfg, "backstepping_slip", ctl::GainSet{}), ctl::Status::kOk);
  EXPECT_TRUE(loop.estimates_slip());
  ASSERT_EQ(loop.reset({0, 0, 0}, 0.0), ctl::Status::kOk);
  ctl::Measurements m;
  m.t_s = 0.005;
  m.accel_body_mps2 = {0.0, 0.0, 9.81};
  const ctl::Command cmd = loop.step(m, nullptr, t51_reference().at(0.0));
  EXPECT_TRUE(ctl::is_usable(cmd.status));
  const Eigen::Vector2d Fn = ctl::models::static_normal_loads(cfg.platform, 0.47);
  EXPECT_WITHIN(loop.state().normal_load_N.x(), Fn.x(), absolute(1e-9));
  EXPECT_WITHIN(loop.state().theta.y(), 1.5, absolute(0.0));
  EXPECT_TRUE(cmd.torque_Nm.allFinite());
}

TEST(BacksteppingSlip, OracleStatesWithoutAnOracleGiveAnErrorAndZeroTorque) {
  ctl::LoopConfig cfg;
  cfg.platform = ctl::models::example_platform();
  cfg.state_source = ctl::StateSource::kOracle;
  ctl::ControlLoop loop;
  ASSERT_EQ(loop.configure(cfg, "backstepping_slip", ctl::GainSet{}), ctl::Status::kOk);
  EXPECT_FALSE(loop.estimates_slip());
  ASSERT_EQ(loop.reset({0, 0, 0}, 0.0), ctl::Status::kOk);
  ctl::Measurements m;
  const ctl::Command cmd = loop.step(m, nullptr, t51_reference().at(0.0));
  EXPECT_EQ(cmd.status, ctl::Status::kMissingOracle);
  EXPECT_EQ(cmd.torque_Nm, Eigen::Vector2d::Zero());
}
