// Backstepping through body and wheel dynamics with LuGre slip (4.4) on T5.1.
#include <gtest/gtest.h>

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

TEST(BacksteppingSlip, MissingFrictionStateGivesAnErrorAndZeroTorque) {
  // the chair's odometry has no bristle or load estimate: the slip law refuses to act
  ctl::LoopConfig cfg;
  cfg.platform = ctl::models::example_platform();
  ctl::ControlLoop loop;
  ASSERT_EQ(loop.configure(cfg, "backstepping_slip", ctl::GainSet{}), ctl::Status::kOk);
  EXPECT_TRUE(loop.law()->needs_friction_state());
  ASSERT_EQ(loop.reset({0, 0, 0}, 0.0), ctl::Status::kOk);
  ctl::Measurements m;
  const ctl::Command cmd = loop.step(m, nullptr, t51_reference().at(0.0));
  EXPECT_EQ(cmd.status, ctl::Status::kNumericalFailure);
  EXPECT_EQ(cmd.torque_Nm, Eigen::Vector2d::Zero());
}
