// The EKF's estimation metrics (summary.json's "estimation" block) on synthetic logs whose
// errors are known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "../batch/synthetic_log.hpp"
#include "wheeltwin/run/estimation_metrics.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::run {
namespace {

using wheeltwin::testing::absolute;

TEST(EstimationMetrics, RmsAndLargestErrorPerQuantityAgainstTheTruth) {
  // speed error +0.02 m/s for the first half, -0.04 for the second: RMS sqrt(0.001), max
  // 0.04; heading off by 0.1 rad across the wrap (3.1 against 3.2 - 2 pi)
  const auto rows = log_of(1.99, [](Row& r) {
    r.estimate.present = true;
    r.eta = {1.0, 0.5};
    r.estimate.eta = {r.t_s < 0.995 ? 1.02 : 0.96, 0.5};
    r.pose_P = {3.0, 4.0, 3.1};
    r.estimate.pose_P = {3.3, 4.4, 3.1 + 0.1 - 2.0 * M_PI};
    r.normal_load_N = {800.0, 400.0};
    r.estimate.normal_load_N = {880.0, 400.0};
    r.theta = {2.0, 2.0};
    r.estimate.theta = 2.5;
    r.estimate.theta_sigma = r.t_s < 0.495 ? 0.3 : 0.2;  // 2 sigma covers 0.5 for a quarter
  });
  const EstimationMetrics m = compute_estimation_metrics(rows);
  ASSERT_TRUE(m.present);
  EXPECT_EQ(m.rows, 200u);
  const auto err = [&m](Estimated q) { return m.errors[static_cast<std::size_t>(q)]; };
  EXPECT_WITHIN(err(Estimated::kSpeed).rms, std::sqrt(0.5 * 0.02 * 0.02 + 0.5 * 0.04 * 0.04),
                absolute(1e-12));
  EXPECT_WITHIN(err(Estimated::kSpeed).max, 0.04, absolute(1e-12));
  EXPECT_WITHIN(err(Estimated::kYawRate).max, 0.0, absolute(1e-15));
  EXPECT_WITHIN(err(Estimated::kHeading).max, 0.1, absolute(1e-12));
  EXPECT_WITHIN(err(Estimated::kPosition).rms, 0.5, absolute(1e-12));
  EXPECT_WITHIN(err(Estimated::kLoadRight).rms, 80.0, absolute(1e-9));
  EXPECT_WITHIN(err(Estimated::kTheta).max, 0.5, absolute(1e-12));
  EXPECT_WITHIN(m.theta_within_2sigma_share, 0.25, absolute(1e-12));
  EXPECT_STREQ(estimated_name(Estimated::kLoadLeft), "load_left_N");
}

TEST(EstimationMetrics, RowsWithoutEstimatesLeaveTheBlockAbsent) {
  const auto rows = log_of(1.0, [](Row& r) { r.eta = {1.0, 0.0}; });
  EXPECT_FALSE(compute_estimation_metrics(rows).present);
}

}  // namespace
}  // namespace wheeltwin::run
