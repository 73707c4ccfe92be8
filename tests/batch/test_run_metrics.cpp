// The per-run metrics of issue 6 on synthetic logs whose values are known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_log.hpp"
#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::run {
namespace {

using wheeltwin::testing::absolute;

TEST(RunMetrics, ChatteringCountsTorqueSignChangesPerSecondAboveTheDeadband) {
  // right wheel flips sign every 0.1 s for 2 s (20 changes), left stays inside the deadband
  const auto rows = log_of(2.0, [](Row& r) {
    const int k = static_cast<int>(std::floor(r.t_s / 0.1 + 1e-9));
    r.torque_Nm = Eigen::Vector2d(k % 2 ? -5.0 : 5.0, k % 2 ? -0.2 : 0.2);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{.torque_limit_Nm = 60});
  EXPECT_WITHIN(m.torque_sign_changes_per_s, 20.0 / 2.0, absolute(1e-9));
  EXPECT_WITHIN(m.torque_saturation_time_s, 0.0, absolute(1e-12));
}

TEST(RunMetrics, SaturationTimeIsTheTimeAtTheTorqueLimit) {
  // at the limit for t in [0.5, 1.5) s
  const auto rows = log_of(2.0, [](Row& r) {
    r.torque_Nm = Eigen::Vector2d(r.t_s >= 0.5 - 1e-9 && r.t_s < 1.5 - 1e-9 ? 60.0 : 10.0, 0.0);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{.torque_limit_Nm = 60});
  EXPECT_WITHIN(m.torque_saturation_time_s, 1.0, absolute(1e-9));
  EXPECT_TRUE(std::isnan(compute_metrics(rows).torque_saturation_time_s));
}

TEST(RunMetrics, SlipRatioPeakAndTimeAboveThresholdPerWheel) {
  // r = 0.2 m, w = 10 rad/s: rim 2 m/s; right slip 0.5 m/s (ratio 0.25) during 1 s of 2 s
  const auto rows = log_of(2.0, [](Row& r) {
    r.wheel_speed_radps = Eigen::Vector2d(10.0, 10.0);
    r.slip_mps = Eigen::Vector2d(r.t_s < 1.0 - 1e-9 ? 0.5 : 0.0, 0.1);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{.wheel_radius_m = 0.2});
  EXPECT_WITHIN(m.peak_slip_ratio_r, 0.25, absolute(1e-12));
  EXPECT_WITHIN(m.peak_slip_ratio_l, 0.05, absolute(1e-12));
  EXPECT_WITHIN(m.slip_time_above_r_s, 1.0, absolute(1e-9));
  EXPECT_WITHIN(m.slip_time_above_l_s, 0.0, absolute(1e-12));
}

TEST(RunMetrics, ComfortFromSpeedsAndStoppingDistanceAfterTheReferenceStops) {
  // v ramps at 0.5 m/s^2 to 1 m/s (2 s), the reference stops at 2 s, the chair brakes at
  // 1 m/s^2 to rest: stopping distance v^2 / 2a = 0.5 m; turn rate 0.2 rad/s throughout
  const auto rows = log_of(4.0, [](Row& r) {
    const double t = r.t_s;
    const double v = t < 2.0 ? 0.5 * t : std::max(0.0, 1.0 - (t - 2.0));
    r.eta = Eigen::Vector2d(v, 0.2);
    r.ref.eta = Eigen::Vector2d(t < 2.0 - 1e-9 ? 1.0 : 0.0, 0.0);
  });
  // positions: integrate v along x
  auto with_pose = rows;
  for (std::size_t i = 1; i < with_pose.size(); ++i)
    with_pose[i].pose_C.x() =
        with_pose[i - 1].pose_C.x() + 0.01 * 0.5 * (rows[i - 1].eta.x() + rows[i].eta.x());
  const Metrics m = compute_metrics(with_pose, MetricLimits{});
  EXPECT_WITHIN(m.peak_longitudinal_accel_mps2, 1.0, absolute(1e-6));
  EXPECT_WITHIN(m.peak_lateral_accel_mps2, 0.2, absolute(1e-6));
  // jerk: the step from +0.5 to -1 m/s^2 within one log interval
  EXPECT_WITHIN(m.peak_jerk_mps3, 1.5 / 0.01, absolute(1e-3));
  EXPECT_WITHIN(m.stopping_distance_m, 0.5, absolute(0.01));
}

TEST(RunMetrics, NoStopMeansNoStoppingDistance) {
  const auto rows = log_of(1.0, [](Row& r) { r.ref.eta = Eigen::Vector2d(0.5, 0.0); });
  EXPECT_TRUE(std::isnan(compute_metrics(rows, MetricLimits{}).stopping_distance_m));
}

}  // namespace
}  // namespace wheeltwin::run
