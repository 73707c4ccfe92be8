// The three showcase paths build, keep the default limits, and print their summaries.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_trajectory_fixtures.hpp"
#include "wheeltwin/control/trajectory/path_trajectory.hpp"
#include "wheeltwin/control/trajectory/plan_summary.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
namespace wt = wheeltwin::testing;

namespace {

void check_showcase(const char* name, const std::vector<wc::Waypoint>& w) {
  auto path = wc::BezierPath::from_waypoints(w);
  ASSERT_TRUE(path.ok()) << name << ": " << path.error().message();
  const wc::SpeedLimits lim;
  auto traj = wc::PathTrajectory::plan(std::move(path).value(), lim);
  ASSERT_TRUE(traj.ok()) << name << ": " << traj.error().message();
  const auto s = wc::summarise_plan(traj.value(), 0.005);
  ASSERT_TRUE(s.ok());
  const wc::PlanSummary& p = s.value();
  std::printf(
      "%s: length %.3f m, duration %.2f s, peak v %.3f m/s, w %.3f rad/s, a_long %.3f, "
      "a_lat %.3f m/s^2, jerk %.3f m/s^3, max |kappa| %.3f 1/m\n",
      name, p.length_m, p.duration_s, p.peak_speed_mps, p.peak_yaw_rate_radps, p.peak_a_long_mps2,
      p.peak_a_lat_mps2, p.peak_jerk_mps3, traj.value().path().max_abs_curvature_1pm());
  EXPECT_LE(p.peak_speed_mps, lim.v_max_mps + 1e-12);
  EXPECT_LE(p.peak_a_long_mps2, lim.a_long_max_mps2 + 1e-12);
  EXPECT_LE(p.peak_a_lat_mps2, lim.a_lat_max_mps2 * (1.0 + 1e-9));
  EXPECT_LE(p.peak_jerk_mps3, lim.jerk_max_mps3 + 1e-12);
}

}  // namespace

TEST(TrajectoryShowcase, CorridorDoorwayStaysInTheCorridorAndGoesStraightThroughTheDoor) {
  check_showcase("corridor_doorway", wt::corridor_doorway());
  auto path = wc::BezierPath::from_waypoints(wt::corridor_doorway());
  ASSERT_TRUE(path.ok());
  for (double s = 0.0; s <= path.value().length_m(); s += 0.01) {
    const wc::PathPoint p = path.value().at(s);
    // the axle midpoint keeps 0.35 m off the corridor walls before the door
    if (p.p_m.y() < 2.0) {
      EXPECT_GE(p.p_m.y(), 0.35) << "s " << s;
      EXPECT_LE(p.p_m.y(), 1.65 + (p.p_m.x() > 4.6 && p.p_m.x() < 5.4 ? 1.0 : 0.0)) << "s " << s;
    }
    // inside the door frame band the chair is centred and facing through
    if (p.p_m.y() > 1.2 && p.p_m.y() < 2.8) {
      EXPECT_WITHIN(p.p_m.x(), 5.0, wt::absolute(1e-9));
      EXPECT_WITHIN(p.heading_rad, wt::kPi / 2.0, wt::absolute(1e-9));
    }
  }
}

TEST(TrajectoryShowcase, FigureEightClosesOnItsStart) {
  check_showcase("figure_eight", wt::figure_eight());
  auto path = wc::BezierPath::from_waypoints(wt::figure_eight());
  ASSERT_TRUE(path.ok());
  const wc::PathPoint a = path.value().at(0.0), b = path.value().at(path.value().length_m());
  EXPECT_WITHIN((a.p_m - b.p_m).norm(), 0.0, wt::absolute(1e-9));
  // the heading unwinds: one loop left, one loop right
  EXPECT_WITHIN(b.heading_rad - a.heading_rad, 0.0, wt::absolute(1e-9));
}

TEST(TrajectoryShowcase, ParkingEntersTheBayStraightAndCentred) {
  check_showcase("parking_bay", wt::parking_bay());
  auto path = wc::BezierPath::from_waypoints(wt::parking_bay());
  ASSERT_TRUE(path.ok());
  for (double s = 0.0; s <= path.value().length_m(); s += 0.01) {
    const wc::PathPoint p = path.value().at(s);
    if (p.p_m.y() >= 1.4) {
      EXPECT_WITHIN(p.p_m.x(), 4.0, wt::absolute(1e-9));
      EXPECT_WITHIN(p.heading_rad, wt::kPi / 2.0, wt::absolute(1e-9));
    }
  }
}
