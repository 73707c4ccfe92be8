// PathTrajectory: limit compliance on random paths, derivatives against central differences,
// no allocation while evaluating, the centre-of-mass point, and infeasible limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_trajectory_fixtures.hpp"
#include "wheeltwin/control/trajectory/path_trajectory.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
namespace wt = wheeltwin::testing;

namespace {

wc::PathTrajectory plan(const std::vector<wc::Waypoint>& w, const wc::SpeedLimits& lim = {}) {
  auto path = wc::BezierPath::from_waypoints(w);
  EXPECT_TRUE(path.ok()) << (path.ok() ? "" : path.error().message());
  auto traj = wc::PathTrajectory::plan(std::move(path).value(), lim);
  EXPECT_TRUE(traj.ok()) << (traj.ok() ? "" : traj.error().message());
  return std::move(traj).value();
}

// true when the stencil [t - h, t + h] straddles a jerk knot or a segment join
bool stencil_is_smooth(const wc::PathTrajectory& traj, double t, double h) {
  const auto& k = traj.profile().knot_times_s();
  const auto it = std::lower_bound(k.begin(), k.end(), t - h);
  if (it != k.end() && *it <= t + h) return false;
  return traj.state_at(t - h).point.segment == traj.state_at(t + h).point.segment;
}

}  // namespace

TEST(PathTrajectory, RandomPathsKeepSpeedAccelerationJerkAndLateralLimits) {
  wc::SpeedLimits lim;
  lim.v_max_mps = 1.2;
  lim.a_long_max_mps2 = 1.0;
  lim.jerk_max_mps3 = 2.0;
  lim.a_lat_max_mps2 = 0.6;
  for (int n = 0; n < wt::random_path_count(); ++n) {
    const wc::PathTrajectory traj = plan(wt::random_waypoints(500 + n), lim);
    double peak_lat = 0.0;
    for (double t = 0.0; t <= traj.duration_s(); t += 0.005) {
      const wc::Reference r = traj.at(t);
      const wc::PathTrajectory::State st = traj.state_at(t);
      const double v = r.eta.x();
      ASSERT_GE(v, -1e-12);
      ASSERT_LE(v, lim.v_max_mps + 1e-12) << "t " << t;
      ASSERT_LE(std::abs(r.eta_dot.x()), lim.a_long_max_mps2 + 1e-12) << "t " << t;
      ASSERT_LE(std::abs(r.eta_ddot.x()), lim.jerk_max_mps3 + 1e-12) << "t " << t;
      // lateral acceleration from the geometry and from the reference speeds
      const double a_lat = v * v * std::abs(st.point.curvature_1pm);
      ASSERT_LE(a_lat, lim.a_lat_max_mps2 * (1.0 + 1e-3)) << "t " << t;
      ASSERT_WITHIN(std::abs(v * r.eta.y()), a_lat, (wt::Tolerance{1e-12, 1e-12}));
      peak_lat = std::max(peak_lat, a_lat);
    }
    // starts and ends at rest on the path ends
    const wc::Reference end = traj.at(traj.duration_s());
    EXPECT_WITHIN(end.eta.x(), 0.0, wt::absolute(1e-12));
    EXPECT_WITHIN((end.pose.head<2>() - traj.path().at(traj.path().length_m()).p_m).norm(), 0.0,
                  wt::absolute(1e-9));
    EXPECT_GT(peak_lat, 0.0);
  }
}

TEST(PathTrajectory, EveryDerivativeMatchesCentralDifferences) {
  for (int n = 0; n < wt::random_path_count(); ++n) {
    const wc::PathTrajectory traj = plan(wt::random_waypoints(600 + n));
    const double h = 1e-5;
    int checked = 0;
    for (double t = 0.02; t < traj.duration_s() - 0.02; t += 0.0731) {
      if (!stencil_is_smooth(traj, t, 2 * h)) continue;
      const wc::Reference m = traj.at(t - h), c = traj.at(t), p = traj.at(t + h);
      const double v = c.eta.x(), th = c.pose.z();
      // P moves along its heading at v (no lateral motion), turning at w
      EXPECT_WITHIN((p.pose.x() - m.pose.x()) / (2 * h), v * std::cos(th), wt::absolute(2e-5));
      EXPECT_WITHIN((p.pose.y() - m.pose.y()) / (2 * h), v * std::sin(th), wt::absolute(2e-5));
      EXPECT_WITHIN((p.pose.z() - m.pose.z()) / (2 * h), c.eta.y(), wt::absolute(2e-5));
      // first and second derivatives of the speeds
      for (int i = 0; i < 2; ++i) {
        EXPECT_WITHIN((p.eta(i) - m.eta(i)) / (2 * h), c.eta_dot(i), wt::absolute(1e-4))
            << "eta " << i << " t " << t;
        EXPECT_WITHIN((p.eta_dot(i) - m.eta_dot(i)) / (2 * h), c.eta_ddot(i), wt::absolute(1e-3))
            << "eta_dot " << i << " t " << t;
      }
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

TEST(PathTrajectory, EvaluationAllocatesNothing) {
  const wc::PathTrajectory traj = plan(wt::figure_eight());
  const wc::ReferenceTrajectory& base = traj;
  double sink = 0.0;
  wt::AllocationCounter count;
  for (double t = -1.0; t < traj.duration_s() + 1.0; t += 0.01) sink += base.at(t).pose.x();
  EXPECT_EQ(count.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(PathTrajectory, CentreOfMassOfAPathDrawnForCPassesTheDrawnWaypoints) {
  const double d = 0.25;
  const std::vector<wc::Waypoint> com = wt::parking_bay();
  const wc::PathTrajectory traj = plan(wc::axle_waypoints_from_com(com, d));
  for (std::size_t i = 0; i < com.size(); ++i) {
    // the time P passes waypoint i, found by bisection on s(t)
    const double s_i = traj.path().segment_start_s(i);
    double lo = 0.0, hi = traj.duration_s();
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (traj.state_at(mid).profile.q < s_i ? lo : hi) = mid;
    }
    const Eigen::Vector2d C = wc::centre_of_mass_point(traj.at(hi), d);
    EXPECT_WITHIN(C.x(), com[i].x_m, wt::absolute(1e-6));
    EXPECT_WITHIN(C.y(), com[i].y_m, wt::absolute(1e-6));
  }
}

TEST(PathTrajectory, StraightRunIsALineAtTheStartHeading) {
  const Eigen::Vector3d start(1.0, -2.0, 0.7);
  auto traj = wc::PathTrajectory::straight(start, 4.0, {});
  ASSERT_TRUE(traj.ok()) << traj.error().message();
  const wc::Reference mid = traj.value().at(0.5 * traj.value().duration_s());
  const Eigen::Vector2d off = mid.pose.head<2>() - start.head<2>();
  EXPECT_WITHIN(off.norm(), 2.0, wt::absolute(1e-6));
  EXPECT_WITHIN(std::atan2(off.y(), off.x()), 0.7, wt::absolute(1e-9));
  EXPECT_WITHIN(mid.eta.y(), 0.0, wt::absolute(1e-12));
  EXPECT_FALSE(wc::PathTrajectory::straight(start, -1.0, {}).ok());
}

TEST(PathTrajectory, InfeasibleLimitsAreErrors) {
  const auto path = [] {
    return std::move(wc::BezierPath::from_waypoints(wt::figure_eight())).value();
  };
  wc::SpeedLimits lim;
  lim.a_lat_max_mps2 = 0.0;
  auto e = wc::PathTrajectory::plan(path(), lim);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().segment, -1);
  EXPECT_NE(e.error().rule.find("a_lat_max"), std::string::npos) << e.error().rule;

  lim = {};
  lim.jerk_max_mps3 = -1.0;
  EXPECT_FALSE(wc::PathTrajectory::plan(path(), lim).ok());
  lim = {};
  lim.v_max_mps = 0.0;
  EXPECT_FALSE(wc::PathTrajectory::plan(path(), lim).ok());

  // a lateral limit so small that the curves would need a crawl: names the segment
  lim = {};
  lim.a_lat_max_mps2 = 1e-7;
  e = wc::PathTrajectory::plan(path(), lim);
  ASSERT_FALSE(e.ok());
  EXPECT_GE(e.error().segment, 0);
  EXPECT_NE(e.error().rule.find("caps the speed"), std::string::npos) << e.error().rule;
}

TEST(PathTrajectory, YawRateAndYawAccelerationCapsHoldOnRandomPaths) {
  // caps below what the same paths reach without them (checked), so the caps do the work
  wc::SpeedLimits free;
  free.v_max_mps = 1.2;
  free.a_lat_max_mps2 = 1.5;
  wc::SpeedLimits capped = free;
  capped.w_max_radps = 0.6;
  capped.w_dot_max_radps2 = 1.0;
  int binding = 0;
  for (int n = 0; n < std::min(wt::random_path_count(), 6); ++n) {
    const auto w = wt::random_waypoints(700 + n);
    const wc::PathTrajectory loose = plan(w, free);
    const wc::PathTrajectory tight = plan(w, capped);
    double w_loose = 0.0, wd_loose = 0.0, w_tight = 0.0, wd_tight = 0.0;
    for (double t = 0.0; t <= loose.duration_s(); t += 0.005) {
      w_loose = std::max(w_loose, std::abs(loose.at(t).eta.y()));
      wd_loose = std::max(wd_loose, std::abs(loose.at(t).eta_dot.y()));
    }
    for (double t = 0.0; t <= tight.duration_s(); t += 0.0005) {
      w_tight = std::max(w_tight, std::abs(tight.at(t).eta.y()));
      wd_tight = std::max(wd_tight, std::abs(tight.at(t).eta_dot.y()));
    }
    EXPECT_LE(w_tight, capped.w_max_radps * (1.0 + 1e-6)) << "path " << n;
    EXPECT_LE(wd_tight, capped.w_dot_max_radps2 * (1.0 + 1e-6)) << "path " << n;
    binding += w_loose > capped.w_max_radps || wd_loose > capped.w_dot_max_radps2;
  }
  EXPECT_GT(binding, 0) << "no path needed the caps";
}
