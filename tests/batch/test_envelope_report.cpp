// The envelope report's classification per stratum on hand-made result rows, and the
// stability command's overrides from a runtime configuration.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "wheeltwin/batch/envelope_report.hpp"
#include "wheeltwin/batch/stability_suite.hpp"

namespace wheeltwin::batch {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ResultRow row(const std::string& law, const std::string& status, double slip_s, double feasible,
              double pos_m, double ct_m, double delay_s = kNaN) {
  ResultRow r;
  r.scenario = "envelope-circle";
  r.sweep_values = {{"controller.type", law}};
  r.sample_values = {{"road.theta", "2"}};
  r.status = status;
  r.metrics = {{"cross_track_max_m", ct_m},
               {"max_position_error_from_3s_m", pos_m},
               {"reference_delay_s", delay_s},
               {"reference_feasible", feasible},
               {"slip_over_0p3_s", slip_s}};
  return r;
}

TEST(EnvelopeReport, CountsEachBoundPerStratumAndOverAll) {
  const std::vector<ResultRow> rows = {
      row("kanayama", "ok", 0.1, 1, 0.05, 0.02),       // feasible, within
      row("kanayama", "ok", 0.6, 1, 0.12, 0.05),       // slip too long, position missed
      row("kanayama", "ok", 0.0, 0, 1.50, 0.10, 1.2),  // infeasible, path kept, delay
      row("sliding_mode", "tipped", 2.0, 0, kNaN, kNaN),
      row("sliding_mode", "diverged", kNaN, 1, kNaN, kNaN)};
  const auto c = classify_envelope(rows, "off", {"controller.type"});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].stratum, "envelope-circle controller.type=kanayama");
  EXPECT_EQ(c[0].runs, 3);
  EXPECT_EQ(c[0].slip_over, 1);
  EXPECT_EQ(c[0].feasible, 2);
  EXPECT_EQ(c[0].feasible_position_ok, 1);
  EXPECT_EQ(c[0].infeasible, 1);
  EXPECT_EQ(c[0].infeasible_cross_track_ok, 1);
  EXPECT_EQ(c[0].delay_reported, 1);
  EXPECT_DOUBLE_EQ(c[0].delay_max_s, 1.2);
  EXPECT_FALSE(c[0].met());
  EXPECT_EQ(c[1].tipped, 1);
  EXPECT_EQ(c[1].diverged, 1);
  EXPECT_EQ(c[1].slip_over, 1);
  // a failed run never counts as within its error bound
  EXPECT_EQ(c[1].feasible_position_ok, 0);
  EXPECT_EQ(c[2].stratum, "all");
  EXPECT_EQ(c[2].runs, 5);
  EXPECT_EQ(c[2].tipped, 1);
  EXPECT_TRUE(std::isnan(c[1].delay_mean_s));
}

TEST(EnvelopeReport, AStratumWhoseRunsAllMeetTheBoundsIsMet) {
  const auto c = classify_envelope(
      {row("kanayama", "ok", 0.5, 1, 0.10, 0.3), row("kanayama", "ok", 0.0, 0, 2.0, 0.15)}, "on",
      {});
  EXPECT_EQ(c[0].stratum, "envelope-circle");
  EXPECT_TRUE(c[0].met());
}

TEST(StabilityOverrides, RunTheConfigurationsControllerAndLimitsThroughSil) {
  const Values v = stability_overrides(WHEELTWIN_SOURCE_DIR "/chair/config/chair.yaml", {});
  auto value = [&](const std::string& key) {
    for (const auto& [k, x] : v) {
      if (k == key) return x;
    }
    return std::string("<absent>");
  };
  EXPECT_EQ(value("deploy.mode"), "sil");
  EXPECT_EQ(value("controller.type"), "kanayama");
  EXPECT_EQ(value("controller.torque_limit_Nm"), "60");
  EXPECT_EQ(value("controller.rate_hz"), "200");
  EXPECT_EQ(value("controller.gains.k_x"), "1.5");
}

TEST(StabilityOverrides, AGainsFileOfAnotherLawIsRefused) {
  // a scratch file, never one in the folder the test happens to run from
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("stability_other_law_gains_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  std::ofstream(file) << "law: backstepping_slip\ngains: {k_x: 2}\n";
  EXPECT_THROW(stability_overrides(WHEELTWIN_SOURCE_DIR "/chair/config/chair.yaml", file),
               std::exception);
  std::filesystem::remove(file);
}

TEST(RunPlanOverrides, ASetIsAppliedAfterTheSweepAndShowsAsASweepValue) {
  Values o;
  EXPECT_EQ(parse_override("road.theta=3", o), "");
  EXPECT_NE(parse_override("road.theta", o), "");
  EXPECT_NE(parse_override("road..theta=1", o), "");
  const auto runs =
      expand_file(WHEELTWIN_SOURCE_DIR "/scenarios/sweeps/straight_speed_gain.yaml", o);
  ASSERT_FALSE(runs.empty());
  for (const RunSpec& r : runs) {
    EXPECT_DOUBLE_EQ(r.scenario.road.theta, 3.0);
    EXPECT_EQ(r.sweep_values.back().first, "road.theta");
  }
  EXPECT_NE(
      runs.front().id,
      expand_file(WHEELTWIN_SOURCE_DIR "/scenarios/sweeps/straight_speed_gain.yaml").front().id);
}

}  // namespace
}  // namespace wheeltwin::batch
