// The wheel-lift scale of the stability tests (after ISO 7176-2) against synthetic load
// traces: each class boundary and the 20 ms rule.
#include <gtest/gtest.h>

#include <stdexcept>

#include "wheeltwin/run/wheel_lift.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::run {
namespace {

using wheeltwin::testing::absolute;

// a trace of n samples every 1 ms, all wheels at 400 N, rollers unloaded
LoadTrace steady(int n) {
  LoadTrace t;
  for (int i = 0; i < n; ++i) {
    t.t_s.push_back(0.001 * i);
    t.wheel_N.push_back({400, 400, 200, 200});
    t.anti_tip_N.push_back({0, 0});
  }
  return t;
}

// wheel w without load for k samples from sample 100
LoadTrace lifted(int w, int k) {
  LoadTrace t = steady(1000);
  for (int i = 100; i < 100 + k; ++i)
    t.wheel_N[static_cast<std::size_t>(i)][static_cast<std::size_t>(w)] = 0.0;
  return t;
}

TEST(WheelLift, SteadyLoadsScoreNoWheelLift) {
  const LiftScore s = score_wheel_lift(steady(500));
  EXPECT_EQ(s.cls, LiftClass::kNoLift);
  EXPECT_EQ(lift_score(s.cls), 3);
  EXPECT_WITHIN(s.min_load_N, 200.0, absolute(0.0));
  EXPECT_EQ(s.min_load_wheel, 2);
}

TEST(WheelLift, LossOfContactOfExactly20msIsNoLift) {
  // 20 samples at 1 ms: 20 ms without load, not longer than 20 ms
  const LiftScore s = score_wheel_lift(lifted(2, 20));
  EXPECT_EQ(s.cls, LiftClass::kNoLift);
  EXPECT_WITHIN(s.longest_lift_s[2], 0.020, absolute(1e-12));
}

TEST(WheelLift, LossOfContactLongerThan20msIsTransientWheelLift) {
  const LiftScore s = score_wheel_lift(lifted(3, 21));
  EXPECT_EQ(s.cls, LiftClass::kTransientLift);
  EXPECT_EQ(lift_score(s.cls), 2);
  EXPECT_EQ(s.lifted_wheel, 3);
  EXPECT_WITHIN(s.longest_lift_s[3], 0.021, absolute(1e-12));
  EXPECT_WITHIN(s.first_lift_t_s, 0.100, absolute(1e-12));
}

TEST(WheelLift, LoadBelowTheContactThresholdCountsAsNoNormalForce) {
  LoadTrace t = lifted(0, 30);
  for (int i = 100; i < 130; ++i) t.wheel_N[static_cast<std::size_t>(i)][0] = 0.99;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kTransientLift);
  for (int i = 100; i < 130; ++i) t.wheel_N[static_cast<std::size_t>(i)][0] = 1.0;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kNoLift);
}

TEST(WheelLift, ShortGapsDoNotAddUp) {
  // two 15 ms losses 5 ms apart: neither lasts longer than 20 ms
  LoadTrace t = steady(1000);
  for (int i = 100; i < 115; ++i) t.wheel_N[static_cast<std::size_t>(i)][1] = 0.0;
  for (int i = 120; i < 135; ++i) t.wheel_N[static_cast<std::size_t>(i)][1] = 0.0;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kNoLift);
}

TEST(WheelLift, ALiftStillOpenAtTheEndCountsItsLastInterval) {
  LoadTrace t = steady(100);
  for (int i = 79; i < 100; ++i) t.wheel_N[static_cast<std::size_t>(i)][2] = 0.0;
  // samples 79..99, the last one's interval included: 21 ms
  const LiftScore s = score_wheel_lift(t);
  EXPECT_EQ(s.cls, LiftClass::kTransientLift);
  EXPECT_WITHIN(s.longest_lift_s[2], 0.021, absolute(1e-12));
}

TEST(WheelLift, LossOfContactAtAStepEdgeIsATransitionNotLift) {
  LoadTrace t = lifted(0, 100);
  t.transition.assign(t.t_s.size(), {false, false, false, false});
  for (int i = 100; i < 200; ++i) t.transition[static_cast<std::size_t>(i)][0] = true;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kNoLift);
  // one sample outside the transition: a 1 ms loss, not lift
  t.transition[150][0] = false;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kNoLift);
  // the whole loss outside transitions: lift
  for (int i = 100; i < 200; ++i) t.transition[static_cast<std::size_t>(i)][0] = false;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kTransientLift);
}

TEST(WheelLift, AntiTipRollerCarryingLoadLongerThan20msOutranksWheelLift) {
  LoadTrace t = lifted(2, 200);
  for (int i = 150; i < 171; ++i) t.anti_tip_N[static_cast<std::size_t>(i)][1] = 50.0;
  const LiftScore s = score_wheel_lift(t);
  EXPECT_EQ(s.cls, LiftClass::kAntiTipLoad);
  EXPECT_EQ(lift_score(s.cls), 1);
  EXPECT_WITHIN(s.anti_tip_time_s, 0.021, absolute(1e-12));
  EXPECT_WITHIN(s.peak_anti_tip_N, 50.0, absolute(0.0));
  // a 20 ms touch does not count
  t.anti_tip_N[170][1] = 0.0;
  EXPECT_EQ(score_wheel_lift(t).cls, LiftClass::kTransientLift);
}

TEST(WheelLift, TippedRunsScoreTipsOverWhateverTheLoads) {
  LoadTrace t = steady(100);
  t.tipped = true;
  const LiftScore s = score_wheel_lift(t);
  EXPECT_EQ(s.cls, LiftClass::kTipped);
  EXPECT_EQ(lift_score(s.cls), 0);
  EXPECT_STREQ(to_string(s.cls), "tips over");
}

TEST(WheelLift, MalformedTracesAreRefused) {
  LoadTrace t = steady(10);
  t.anti_tip_N.pop_back();
  EXPECT_THROW(score_wheel_lift(t), std::invalid_argument);
  LoadTrace u = steady(10);
  u.t_s[5] = u.t_s[4];
  EXPECT_THROW(score_wheel_lift(u), std::invalid_argument);
}

}  // namespace
}  // namespace wheeltwin::run
