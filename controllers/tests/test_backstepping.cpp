// Backstepping through the no-slip model (4.2) and its robust variant (4.3) on T4.1.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_backstepping_cases.hpp"
#include "wheeltwin/control/backstepping.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using namespace wheeltwin::testing;
namespace ctl = wheeltwin::control;

namespace {

// T4.1: start (1, 1, 0), thresholds from t = 6 s, torque limit 200 N m (generous: the
// dissertation's T4.1 plots no saturation)
CaseSetup t41(const char* law) {
  CaseSetup c;
  c.law = law;
  c.start_P = {1.0, 1.0, 0.0};
  c.duration_s = 20.0;
  c.settle_s = 6.0;
  c.torque_limit_Nm = 200.0;
  return c;
}

// unicycle pose after h seconds at constant speeds (closed form)
Eigen::Vector3d drive(const Eigen::Vector3d& pose, const Eigen::Vector2d& eta, double h) {
  const double th1 = pose.z() + eta.y() * h;
  return {pose.x() + eta.x() / eta.y() * (std::sin(th1) - std::sin(pose.z())),
          pose.y() - eta.x() / eta.y() * (std::cos(th1) - std::cos(pose.z())), th1};
}

}  // namespace

TEST(Backstepping, AlphaDotIsTheTimeDerivativeOfAlpha) {
  // independent check: central difference of alpha along the motion of P and of the reference
  const auto ref = t41_reference();
  const ctl::KinematicGains g{2.0, 4.0, 3.0};
  const Eigen::Vector3d pose(1.3, 0.4, 0.7);
  const Eigen::Vector2d eta(0.9, -0.35);
  const double t = 2.3, h = 1e-5;
  const ctl::KinematicStep k = ctl::kinematic_step(g, pose, eta, ref.at(t));
  const ctl::KinematicStep kp = ctl::kinematic_step(g, drive(pose, eta, h), eta, ref.at(t + h));
  const ctl::KinematicStep km = ctl::kinematic_step(g, drive(pose, eta, -h), eta, ref.at(t - h));
  const Eigen::Vector2d numeric = (kp.alpha - km.alpha) / (2.0 * h);
  EXPECT_WITHIN(k.alpha_dot.x(), numeric.x(), absolute(1e-7));
  EXPECT_WITHIN(k.alpha_dot.y(), numeric.y(), absolute(1e-7));
}

TEST(Backstepping, T41TracksFromSixSecondsWithOracleState) {
  const CaseResult r = run_case(t41("backstepping"), t41_reference());
  std::printf(
      "T4.1 backstepping (oracle): max |e_P| %.2e m, max |e_th| %.2e deg after 6 s, "
      "max |tau| %.1f N m\n",
      r.max_position_error_m, r.max_heading_error_deg, r.max_abs_torque_Nm);
  EXPECT_EQ(r.error_steps, 0);
  EXPECT_LT(r.max_position_error_m, 0.05);
  EXPECT_LT(r.max_heading_error_deg, 3.0);
}

TEST(Backstepping, T41TracksFromSixSecondsWithEncoderOdometry) {
  CaseSetup c = t41("backstepping");
  c.source = ctl::StateSource::kEstimated;
  const CaseResult r = run_case(c, t41_reference());
  std::printf("T4.1 backstepping (odometry): max |e_P| %.2e m, max |e_th| %.2e deg after 6 s\n",
              r.max_position_error_m, r.max_heading_error_deg);
  EXPECT_EQ(r.error_steps, 0);
  EXPECT_LT(r.max_position_error_m, 0.05);
  EXPECT_LT(r.max_heading_error_deg, 3.0);
}

TEST(Backstepping, LyapunovFunctionDecreasesAlongT41) {
  // V' <= 0 for v_r >= 0 on the nominal plant; sampling allows a rise of 1e-9 V(0) per period
  for (const char* law : {"backstepping", "backstepping_robust"}) {
    const CaseResult r = run_case(t41(law), t41_reference());
    EXPECT_LE(r.max_lyapunov_rise, 1e-9 * r.V_start) << law;
    EXPECT_LT(r.V_end, 1e-6 * r.V_start) << law;
  }
}

TEST(BacksteppingRobust, HoldsT41UnderMassMismatchWherePlainDegrades) {
  for (double scale : {0.7, 1.3}) {
    CaseSetup plain = t41("backstepping"), robust = t41("backstepping_robust");
    for (CaseSetup* c : {&plain, &robust}) {
      c->plant.mass_scale = scale;
      c->plant.inertia_scale = scale;
    }
    const CaseResult rp = run_case(plain, t41_reference());
    const CaseResult rr = run_case(robust, t41_reference());
    std::printf(
        "T4.1 mass and inertia x %.1f: final |e_P| plain %.2e m, robust %.2e m; "
        "max after 6 s plain %.2e m, robust %.2e m\n",
        scale, rp.final_position_error_m, rr.final_position_error_m, rp.max_position_error_m,
        rr.max_position_error_m);
    EXPECT_LT(rr.max_position_error_m, 0.05);
    EXPECT_LT(rr.max_heading_error_deg, 3.0);
    // the plain law settles to a visibly larger steady error than the robust one
    EXPECT_GT(rp.final_position_error_m, 1.5 * rr.final_position_error_m);
  }
}
