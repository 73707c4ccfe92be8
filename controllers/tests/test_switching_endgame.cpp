// Point stabilisation T5.2 on the slip plant (theta = 2): the switching end-game reaches the
// pose within 0.02 m and 2 deg; tracking laws with zero reference speeds do not (Brockett).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/switching_endgame.hpp"
#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Outcome {
  double position_error_m = 0.0;   // |(e_x, e_y)| at the end
  double heading_error_rad = 0.0;  // |e_th| at the end
  double heading_swing_rad = 0.0;  // max - min of e_th over the last 5 s
  int error_steps = 0;
  int endgame_entries = 0;
};

// T5.2: goal (2, 0, 0), start (0, 1 m, -5 deg), theta = 2 on both wheels, oracle state
Outcome run_t52(std::string_view law, double duration_s) {
  const wc::PlatformParams p = wc::models::example_platform();
  wc::LoopConfig cfg;
  cfg.platform = p;
  cfg.state_source = wc::StateSource::kOracle;
  wc::ControlLoop loop;
  EXPECT_EQ(loop.configure(cfg, law, wc::GainSet{}), wc::Status::kOk) << law;
  wc::models::PlantOptions opt;
  opt.kind = wc::models::PlantKind::kSlip;
  opt.theta = Eigen::Vector2d::Constant(2.0);
  wc::models::PlantSimulator plant(p, opt);
  const Eigen::Vector3d start(0.0, 1.0, -5.0 * kDeg);
  const Eigen::Vector3d goal(2.0, 0.0, 0.0);
  plant.reset(start);
  EXPECT_EQ(loop.reset(start, 0.0), wc::Status::kOk);
  const wc::HoldPoseTrajectory hold(goal);
  double th_min = 1e9, th_max = -1e9;
  const wc::models::ClosedLoopResult r =
      wc::models::run_closed_loop(loop, hold, plant, duration_s,
                                  [&](double t, const wc::Reference&, const wc::Command&,
                                      const wc::models::PlantSimulator& pl) {
                                    if (t < duration_s - 5.0) return;
                                    const double eth = wc::tracking_error(pl.pose_P(), goal).z();
                                    th_min = std::min(th_min, eth);
                                    th_max = std::max(th_max, eth);
                                  });
  const Eigen::Vector3d e = wc::tracking_error(plant.pose_P(), goal);
  Outcome o;
  o.position_error_m = std::hypot(e.x(), e.y());
  o.heading_error_rad = std::abs(e.z());
  o.heading_swing_rad = th_max - th_min;
  o.error_steps = r.error_steps;
  if (const auto* sw = dynamic_cast<const wc::SwitchingEndgameLaw*>(loop.law())) {
    o.endgame_entries = sw->endgame_entries();
  }
  return o;
}

}  // namespace

TEST(SwitchingEndgame, ReachesTheT52PoseOnASlipperyRoad) {
  const Outcome o = run_t52(wc::SwitchingEndgameLaw::kName, 30.0);
  std::printf("%-20s final |e_p| %.4f m, |e_th| %.3f deg, heading swing %.3f deg, entries %d\n",
              wc::SwitchingEndgameLaw::kName, o.position_error_m, o.heading_error_rad / kDeg,
              o.heading_swing_rad / kDeg, o.endgame_entries);
  EXPECT_EQ(o.error_steps, 0);
  EXPECT_LT(o.position_error_m, 0.02);
  EXPECT_LT(o.heading_error_rad, 2.0 * kDeg);
  EXPECT_LT(o.heading_swing_rad, 0.5 * kDeg);
  EXPECT_EQ(o.endgame_entries, 1);  // no chattering between the two stages
}

TEST(SwitchingEndgame, ImprovesOnTrackingLawsWithZeroReferenceSpeed) {
  const Outcome sw = run_t52(wc::SwitchingEndgameLaw::kName, 30.0);
  // every tracking law of the library that runs on this plant, for the record
  for (const char* name : wc::law_names()) {
    const std::string_view n(name);
    if (n == wc::SwitchingEndgameLaw::kName) continue;
    const Outcome o = run_t52(n, 30.0);
    std::printf(
        "%-20s final |e_p| %.4f m, |e_th| %.3f deg, heading swing %.3f deg, error "
        "steps %d\n",
        name, o.position_error_m, o.heading_error_rad / kDeg, o.heading_swing_rad / kDeg,
        o.error_steps);
    // the baseline of the issue: Kanayama with v_r = w_r = 0 never turns (w = w_r + v_r(..))
    if (n == "kanayama") {
      EXPECT_GT(o.position_error_m, 10.0 * sw.position_error_m);
      EXPECT_GT(o.position_error_m, 0.05);
    }
  }
}
