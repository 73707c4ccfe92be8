// Turn on the spot, sequences of pieces, and the planner summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_trajectory_fixtures.hpp"
#include "wheeltwin/control/trajectory/plan_summary.hpp"
#include "wheeltwin/control/trajectory/sequence_trajectory.hpp"
#include "wheeltwin/control/trajectory/turn_on_spot_trajectory.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
namespace wt = wheeltwin::testing;

namespace {

// evaluating seq over its duration allocates nothing
void expect_evaluation_allocates_nothing(const wc::SequenceTrajectory& seq) {
  wt::AllocationCounter count;
  double sink = 0.0;
  for (double t = 0.0; t < seq.duration_s(); t += 0.01)
    sink += seq.at(t).pose.x() + seq.at(t).pose.z();
  EXPECT_EQ(count.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace

TEST(TurnOnSpot, TurnsByTheAngleWithinTheRateLimitsWithoutMoving) {
  const Eigen::Vector3d start(1.0, 2.0, 0.3);
  const wc::MotionLimits lim{0.8, 1.0, 3.0};
  for (double angle : {-2.5, -0.1, 0.4, 3.14159}) {
    auto turn = wc::TurnOnSpotTrajectory::plan(start, angle, lim);
    ASSERT_TRUE(turn.ok()) << turn.error().message();
    const wc::TurnOnSpotTrajectory& tr = turn.value();
    for (double t = 0.0; t <= tr.duration_s(); t += 0.002) {
      const wc::Reference r = tr.at(t);
      ASSERT_EQ(r.pose.head<2>(), start.head<2>());
      ASSERT_EQ(r.eta.x(), 0.0);
      ASSERT_LE(std::abs(r.eta.y()), lim.v_max + 1e-12);
      ASSERT_LE(std::abs(r.eta_dot.y()), lim.a_max + 1e-12);
      ASSERT_LE(std::abs(r.eta_ddot.y()), lim.j_max + 1e-12);
      // the heading turns towards the target only
      ASSERT_GE(r.eta.y() * angle, -1e-12);
    }
    EXPECT_WITHIN(tr.at(tr.duration_s()).pose.z(), start.z() + angle, wt::absolute(1e-9));
    EXPECT_WITHIN(tr.at(tr.duration_s()).eta.y(), 0.0, wt::absolute(1e-12));
  }
  EXPECT_FALSE(wc::TurnOnSpotTrajectory::plan(start, 0.0, lim).ok());
  EXPECT_FALSE(wc::TurnOnSpotTrajectory::plan(start, 1.0, {0.0, 1.0, 1.0}).ok());
}

TEST(SequenceTrajectory, GoStopTurnGoIsContinuousInPoseAndEndsWhereThePiecesAdd) {
  wc::SequenceTrajectory seq(Eigen::Vector3d(0.0, 0.0, 0.0));
  ASSERT_FALSE(seq.go_straight(3.0, {}).has_value());
  ASSERT_FALSE(seq.hold(1.0).has_value());
  ASSERT_FALSE(seq.turn(wt::kPi / 2.0, wc::default_turn_limits()).has_value());
  ASSERT_FALSE(seq.go_straight(2.0, {}).has_value());
  ASSERT_FALSE(seq.follow({wt::wp(1.0, 4.0, wt::kPi)}, {}).has_value());
  ASSERT_FALSE(seq.constant_speed(0.3, 0.2, 2.0).has_value());
  ASSERT_EQ(seq.piece_count(), 6u);

  // three metres along x, then two along y after the quarter turn
  EXPECT_WITHIN(seq.at(seq.piece_start_s(2)).pose.x(), 3.0, wt::absolute(1e-9));
  EXPECT_WITHIN(seq.at(seq.piece_start_s(4)).pose.y(), 2.0, wt::absolute(1e-9));
  EXPECT_WITHIN(seq.at(seq.piece_start_s(4)).pose.z(), wt::kPi / 2.0, wt::absolute(1e-9));
  EXPECT_WITHIN(seq.at(seq.piece_start_s(5)).pose.x(), 1.0, wt::absolute(1e-9));
  EXPECT_WITHIN(seq.at(seq.piece_start_s(5)).pose.y(), 4.0, wt::absolute(1e-9));

  // the pose does not jump at any boundary: compare just before and just after
  for (std::size_t i = 1; i < seq.piece_count(); ++i) {
    const double t = seq.piece_start_s(i);
    const wc::Reference a = seq.at(t - 1e-9), b = seq.at(t);
    EXPECT_WITHIN((a.pose - b.pose).norm(), 0.0, wt::absolute(1e-8)) << "boundary " << i;
  }
  // after the end: rest at the end pose; evaluation allocates nothing
  const wc::Reference end = seq.at(seq.duration_s() + 5.0);
  EXPECT_EQ(end.pose, seq.end_pose());
  EXPECT_EQ(end.eta, Eigen::Vector2d::Zero());
  expect_evaluation_allocates_nothing(seq);
}

TEST(SequenceTrajectory, FailedAppendNamesThePieceAndLeavesTheSequenceUnchanged) {
  wc::SequenceTrajectory seq(Eigen::Vector3d(0.0, 0.0, 0.0));
  ASSERT_FALSE(seq.go_straight(1.0, {}).has_value());
  const double T = seq.duration_s();
  const auto e = seq.follow({wt::wp(-2.0, 0.0, 0.0)}, {});
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->segment, 1);
  EXPECT_NE(e->rule.find("follow"), std::string::npos) << e->rule;
  EXPECT_NE(e->rule.find("off the chord"), std::string::npos) << e->rule;
  EXPECT_EQ(seq.piece_count(), 1u);
  EXPECT_EQ(seq.duration_s(), T);
  EXPECT_TRUE(seq.hold(-1.0).has_value());
  EXPECT_TRUE(seq.turn(0.0, wc::default_turn_limits()).has_value());
}

TEST(PlanSummary, RowsAndPeaksAgreeWithThePlannedLimits) {
  auto path = wc::BezierPath::from_waypoints(wt::figure_eight());
  ASSERT_TRUE(path.ok()) << path.error().message();
  wc::SpeedLimits lim;
  auto traj = wc::PathTrajectory::plan(std::move(path).value(), lim);
  ASSERT_TRUE(traj.ok()) << traj.error().message();
  std::vector<wc::PlanRow> rows;
  const auto sum = wc::summarise_plan(traj.value(), 0.01, &rows);
  ASSERT_TRUE(sum.ok()) << sum.error().message();
  const wc::PlanSummary& s = sum.value();
  EXPECT_EQ(rows.size(), s.row_count);
  EXPECT_WITHIN(rows.back().t_s, traj.value().duration_s(), wt::absolute(1e-12));
  EXPECT_WITHIN(s.length_m, traj.value().path().length_m(), wt::relative(1e-4));
  EXPECT_LE(s.peak_speed_mps, lim.v_max_mps + 1e-12);
  EXPECT_LE(s.peak_a_long_mps2, lim.a_long_max_mps2 + 1e-12);
  EXPECT_LE(s.peak_jerk_mps3, lim.jerk_max_mps3 + 1e-12);
  EXPECT_LE(s.peak_a_lat_mps2, lim.a_lat_max_mps2 * (1.0 + 1e-9));
  // the curvature column is w / v, the path's curvature
  for (std::size_t i = 0; i < rows.size(); i += 97) {
    if (rows[i].v_mps < 1e-3) continue;
    const double kappa = traj.value().state_at(rows[i].t_s).point.curvature_1pm;
    EXPECT_WITHIN(rows[i].curvature_1pm, kappa, (wt::Tolerance{1e-9, 1e-9}));
  }
  // an endless reference needs a horizon
  const wc::ConstantSpeedTrajectory endless(Eigen::Vector3d::Zero(), 0.5, 0.1);
  EXPECT_FALSE(wc::summarise_plan(endless, 0.01).ok());
  const auto horizon = wc::summarise_plan(endless, 0.01, nullptr, 4.0);
  ASSERT_TRUE(horizon.ok());
  EXPECT_WITHIN(horizon.value().length_m, 2.0, wt::absolute(1e-12));
  EXPECT_WITHIN(horizon.value().peak_a_lat_mps2, 0.05, wt::absolute(1e-12));
}

TEST(SequenceTrajectory, SpeedStepsRampAtTheLimitsAndTheirPoseFollowsTheSpeeds) {
  wc::SequenceTrajectory seq(Eigen::Vector3d(0.5, -1.0, 0.2));
  wc::SpeedLimits lim;
  lim.a_long_max_mps2 = 0.5;
  const wc::MotionLimits turn{0.9, 1.0, 3.0};
  ASSERT_FALSE(seq.speed_step(0.4, 0.0, 2.0, lim, turn).has_value());
  ASSERT_FALSE(seq.speed_step(0.4, 0.3, 1.0, lim, turn).has_value());
  ASSERT_FALSE(seq.speed_step(0.0, 0.0, 1.0, lim, turn).has_value());
  // 0.8 s ramp + 2 s, 0.3 s ramp + 1 s, 0.8 s ramp + 1 s
  EXPECT_WITHIN(seq.duration_s(), 0.8 + 2.0 + 0.3 + 1.0 + 0.8 + 1.0, wt::absolute(1e-12));
  EXPECT_WITHIN(seq.at(0.4).eta.x(), 0.2, wt::absolute(1e-12));
  EXPECT_WITHIN(seq.at(0.4).eta_dot.x(), 0.5, wt::absolute(1e-12));
  EXPECT_WITHIN(seq.at(2.0).eta.x(), 0.4, wt::absolute(1e-12));
  EXPECT_WITHIN(seq.at(seq.piece_start_s(1) + 0.15).eta.y(), 0.15, wt::absolute(1e-12));
  // the first piece is a straight line: 0.16 m of ramp, then 0.8 m at 0.4 m/s
  const Eigen::Vector3d p1 = seq.at(seq.piece_start_s(1)).pose;
  EXPECT_WITHIN(p1.x(), 0.5 + 0.96 * std::cos(0.2), wt::absolute(1e-9));
  EXPECT_WITHIN(p1.y(), -1.0 + 0.96 * std::sin(0.2), wt::absolute(1e-9));
  // the pose integrates the speeds (independent Euler sum at 0.1 ms)
  Eigen::Vector3d q(0.5, -1.0, 0.2);
  const double h = 1e-4;
  for (double t = 0.0; t < seq.duration_s() - h / 2; t += h) {
    const wc::Reference r = seq.at(t + h / 2);
    q += h * Eigen::Vector3d(r.eta.x() * std::cos(q.z()), r.eta.x() * std::sin(q.z()), r.eta.y());
  }
  const Eigen::Vector3d end = seq.at(seq.duration_s()).pose;
  EXPECT_WITHIN((end - q).norm(), 0.0, wt::absolute(1e-5));
  EXPECT_WITHIN(seq.end_speeds().norm(), 0.0, wt::absolute(1e-12));
  EXPECT_TRUE(seq.speed_step(0.0, 0.0, 0.0, lim, turn).has_value());
  expect_evaluation_allocates_nothing(seq);
}

TEST(SequenceTrajectory, ChirpStartsAndEndsAtTheMeanSpeedAndSweepsItsBand) {
  wc::SequenceTrajectory seq(Eigen::Vector3d::Zero());
  wc::SpeedLimits lim;
  ASSERT_FALSE(seq.speed_step(0.4, 0.0, 1.0, lim, wc::default_turn_limits()).has_value());
  const double t0 = seq.duration_s();
  ASSERT_FALSE(seq.chirp(0.1, 0.0, 0.2, 1.0, 20.0).has_value());
  EXPECT_WITHIN(seq.at(t0 + 1e-9).eta.x(), 0.4, wt::absolute(1e-9));
  EXPECT_WITHIN(seq.end_speeds().x(), 0.4, wt::absolute(1e-12));
  // peak speed deviation and acceleration, sampled at 1 ms
  double dv = 0.0, a = 0.0;
  for (double t = t0; t < t0 + 20.0; t += 1e-3) {
    const wc::Reference r = seq.at(t);
    dv = std::max(dv, std::abs(r.eta.x() - 0.4));
    a = std::max(a, std::abs(r.eta_dot.x()));
    // the derivative agrees with a central difference of the speed (away from the ends and
    // the fade's corners at 1 s and 19 s)
    const double fd = (seq.at(t + 1e-6).eta.x() - seq.at(t - 1e-6).eta.x()) / 2e-6;
    const double u = t - t0;
    if (u > 1e-3 && std::abs(u - 1.0) > 1e-5 && std::abs(u - 19.0) > 1e-5) {
      ASSERT_WITHIN(r.eta_dot.x(), fd, wt::absolute(1e-4)) << t;
    }
  }
  EXPECT_WITHIN(dv, 0.1, wt::absolute(1e-3));
  // at most amplitude * (2 pi f1 + 1 / fade) with a 1 s fade
  EXPECT_LE(a, 0.1 * (2.0 * wt::kPi * 1.0 + 1.0));
  EXPECT_GE(a, 0.1 * 2.0 * wt::kPi * 0.9);
  EXPECT_TRUE(seq.chirp(0.1, 0.0, 0.0, 1.0, 20.0).has_value());
}
