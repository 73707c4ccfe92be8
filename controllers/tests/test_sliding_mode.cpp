// Backstepping + sliding mode (4.5) and its robust variant (4.6) on T5.1 / T6.1.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_backstepping_cases.hpp"
#include "wheeltwin/control/sliding_mode.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using namespace wheeltwin::testing;
namespace ctl = wheeltwin::control;

TEST(SlidingMode, T51ConvergesBelowFiveCentimetresFromEightSeconds) {
  const CaseResult r = run_case(t51_setup("sliding_mode"), t51_reference());
  std::printf(
      "T5.1 sliding_mode: max |e_P| %.2e m, max |e_th| %.2e deg after 8 s, max |tau| "
      "%.1f N m\n",
      r.max_position_error_m, r.max_heading_error_deg, r.max_abs_torque_Nm);
  EXPECT_EQ(r.error_steps, 0);
  EXPECT_LT(r.max_position_error_m, 0.05);
}

TEST(SlidingMode, T61BoundaryLayerRemovesTheChattering) {
  CaseSetup sign = t51_setup("sliding_mode"), layer = t51_setup("sliding_mode");
  sign.gains.set("phi", 0.0);
  const CaseResult rs = run_case(sign, t51_reference());
  const CaseResult rl = run_case(layer, t51_reference());
  std::printf(
      "T6.1 chattering (torque-increment sign changes per second per wheel, after 8 s): "
      "sign() %.1f /s with max |e_P| %.2e m; boundary layer phi = 0.2 rad/s %.1f /s with "
      "max |e_P| %.2e m\n",
      rs.torque_reversals_per_s, rs.max_position_error_m, rl.torque_reversals_per_s,
      rl.max_position_error_m);
  EXPECT_LT(rs.max_position_error_m, 0.05);
  EXPECT_LT(rl.max_position_error_m, 0.05);
  EXPECT_GT(rs.torque_reversals_per_s, 10.0);
  EXPECT_LT(rl.torque_reversals_per_s, 0.1 * rs.torque_reversals_per_s);
}

TEST(SlidingMode, LyapunovFunctionDecreasesAlongT51) {
  const CaseResult r = run_case(t51_setup("sliding_mode"), t51_reference());
  EXPECT_LE(r.max_lyapunov_rise, 1e-6 * r.V_start);
  EXPECT_LT(r.V_end, 1e-6 * r.V_start);
}

TEST(SlidingModeRobust, HoldsT51UnderMassMismatchWherePlainDegrades) {
  for (double scale : {0.7, 1.3}) {
    CaseSetup plain = t51_setup("sliding_mode"), robust = t51_setup("sliding_mode_robust");
    CaseSetup slip_bs = t51_setup("backstepping_slip");
    for (CaseSetup* c : {&plain, &robust, &slip_bs}) {
      c->plant.mass_scale = scale;
      c->plant.inertia_scale = scale;
    }
    const CaseResult rp = run_case(plain, t51_reference());
    const CaseResult rr = run_case(robust, t51_reference());
    const CaseResult rb = run_case(slip_bs, t51_reference());
    std::printf(
        "T5.1 mass and inertia x %.1f: final |e_P| backstepping_slip %.2e m, "
        "sliding_mode %.2e m, sliding_mode_robust %.2e m\n",
        scale, rb.final_position_error_m, rp.final_position_error_m, rr.final_position_error_m);
    EXPECT_LT(rr.max_position_error_m, 0.05);
    EXPECT_GT(rp.final_position_error_m, 1.5 * rr.final_position_error_m);
  }
}
