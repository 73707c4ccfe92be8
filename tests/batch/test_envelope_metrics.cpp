// The envelope Monte Carlo's per-run metrics (issue 16) on synthetic logs whose values are
// known by hand: slip above 0.3 m/s, wheel loads, the late position error, cross-track error.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_log.hpp"
#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::run {
namespace {

using wheeltwin::testing::absolute;

TEST(EnvelopeMetrics, SlipOverThresholdIsTheLargerWheelsTotalTimeAbove0p3) {
  // right: |slip| 0.4 m/s in two bursts of 0.3 s (braking and driving); left 0.31 for 0.2 s;
  // exactly 0.3 does not count
  const auto rows = log_of(3.0, [](Row& r) {
    const bool a = r.t_s >= 0.5 - 1e-9 && r.t_s < 0.8 - 1e-9;
    const bool b = r.t_s >= 2.0 - 1e-9 && r.t_s < 2.3 - 1e-9;
    const bool c = r.t_s >= 1.0 - 1e-9 && r.t_s < 1.2 - 1e-9;
    r.slip_mps = Eigen::Vector2d(a ? 0.4 : b ? -0.4 : 0.3, c ? -0.31 : 0.0);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{});
  EXPECT_WITHIN(m.slip_over_0p3_s, 0.6, absolute(1e-9));
}

TEST(EnvelopeMetrics, WheelLoadsAreTheLowestGroundWheelAndTheLargestRollerLoad) {
  const auto rows = log_of(1.0, [](Row& r) {
    r.loads.wheel_N = Eigen::Vector4d(500, 480, 200 - 100 * r.t_s, 210);
    r.loads.anti_tip_N = Eigen::Vector2d(r.t_s > 0.5 ? 30.0 : 0.0, 0.0);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{});
  EXPECT_WITHIN(m.min_wheel_load_N, 100.0, absolute(1e-9));
  EXPECT_WITHIN(m.peak_anti_tip_load_N, 30.0, absolute(1e-12));
}

TEST(EnvelopeMetrics, PositionErrorFrom3sIgnoresTheStart) {
  const auto rows = log_of(5.0, [](Row& r) { r.pos_err_m = r.t_s < 3.0 - 1e-9 ? 2.0 : 0.04; });
  const Metrics m = compute_metrics(rows, MetricLimits{});
  EXPECT_WITHIN(m.max_position_error_from_3s_m, 0.04, absolute(1e-12));
  EXPECT_WITHIN(m.max_position_error_m, 2.0, absolute(1e-12));
}

TEST(EnvelopeMetrics, ARunEndingBefore3sHasNoLatePositionError) {
  const auto rows = log_of(2.0, [](Row& r) { r.pos_err_m = 0.5; });
  EXPECT_TRUE(std::isnan(compute_metrics(rows, MetricLimits{}).max_position_error_from_3s_m));
}

TEST(EnvelopeMetrics, CrossTrackErrorMeasuresTheDistanceFromThePathNotFromTheClock) {
  // the reference runs along y = 0 at 1 m/s; the chair follows 1.5 m behind the clock, 0.1 m
  // to the left of the path: position error ~1.5 m, cross-track 0.1 m
  const auto rows = log_of(6.0, [](Row& r) {
    r.ref.pose = Eigen::Vector3d(r.t_s, 0.0, 0.0);
    r.pose_P = Eigen::Vector3d(std::max(r.t_s - 1.5, 0.0), 0.1, 0.0);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{});
  EXPECT_WITHIN(m.cross_track_max_m, 0.1, absolute(1e-9));
  EXPECT_WITHIN(m.cross_track_rms_m, 0.1, absolute(1e-9));
}

TEST(EnvelopeMetrics, CrossTrackErrorOnACircleIsTheRadialOffset) {
  // reference circle of radius 2 m; the chair on radius 2.2 m, a quarter lap behind
  const double R = 2.0, w = 0.5;
  const auto rows = log_of(8.0, [&](Row& r) {
    const double a = w * r.t_s, b = std::max(a - 1.5708, 0.0);
    r.ref.pose = Eigen::Vector3d(R * std::cos(a), R * std::sin(a), 0.0);
    r.pose_P = Eigen::Vector3d(2.2 * std::cos(b), 2.2 * std::sin(b), 0.0);
  });
  const Metrics m = compute_metrics(rows, MetricLimits{});
  // chords of the logged polyline lie inside the circle by at most R (1 - cos(w dt / 2))
  EXPECT_WITHIN(m.cross_track_max_m, 0.2, absolute(R * (1 - std::cos(w * 0.005)) + 1e-9));
}

TEST(EnvelopeMetrics, WithoutLimitsTheTractionMetricsAreAbsent) {
  const auto rows = log_of(1.0, [](Row&) {});
  const Metrics m = compute_metrics(rows);
  EXPECT_TRUE(std::isnan(m.slip_over_0p3_s));
  EXPECT_TRUE(std::isnan(m.cross_track_max_m));
}

}  // namespace
}  // namespace wheeltwin::run
