// The cost `--dry-run` projects: its counts follow the twin loop's schedule, and its output
// size bounds the files real runs write.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "test_support.hpp"
#include "wheeltwin/batch/batch_runner.hpp"
#include "wheeltwin/batch/run_cost.hpp"

namespace wheeltwin::batch {
namespace {

using testing::fresh_dir;
using testing::straight_scenario;
using testing::write_file;
namespace fs = std::filesystem;

std::size_t lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(RunCost, StepsAndRowsFollowTheTwinLoopsSchedule) {
  const auto dir = fresh_dir("cost_counts");
  // 1 s at 1 ms: 1000 steps; 30 Hz logs every round(33.3) = 33 steps: rows at 0, 33, ... 990
  const auto f = write_file(dir, "s.yaml",
                            straight_scenario("physics: {timestep_s: 0.001}\nlog: {rate_hz: 30}\n"
                                              "sweep:\n  reference.v_mps: [0.1, 0.2, 0.3]\n",
                                              1.0));
  const PlanCost c = project_plan(make_plan({f}));
  EXPECT_EQ(c.runs, 3u);
  EXPECT_EQ(c.largest_file_runs, 3u);
  EXPECT_DOUBLE_EQ(c.largest.physics_steps, 1000.0);
  EXPECT_DOUBLE_EQ(c.largest.log_rows, 31.0);
  EXPECT_DOUBLE_EQ(c.largest.rate_rows, 30.0);
  EXPECT_DOUBLE_EQ(c.total.simulated_s, 3.0);
  EXPECT_DOUBLE_EQ(c.total.log_rows, 93.0);
  EXPECT_DOUBLE_EQ(c.small_files_bytes, 3 * kSmallFilesBytes);
}

TEST(RunCost, ProjectedOutputBoundsRealRunsWithinAFactorOfTwo) {
  // a straight line on the plain contact (several columns stay 0) and a circle on LuGre
  // (every column moves): the projection is an upper bound of timeseries.csv and replay.csv,
  // at most twice their real size; summary.json and road.json stay within their allowance
  const auto dir = fresh_dir("cost_sizes");
  const auto straight =
      write_file(dir, "a.yaml", straight_scenario("sweep:\n  reference.v_mps: [0.2, 0.4]\n", 0.6));
  const auto circle = write_file(
      dir, "b.yaml",
      "name: circle\nduration_s: 0.6\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"
      "reference: {type: constant, v_mps: 0.3, w_radps: 0.3}\n"
      "controller: {type: kanayama, state_source: oracle}\nroad: {contact: lugre, theta: 1.0}\n");
  const RunPlan plan = make_plan({straight, circle});
  ASSERT_EQ(plan.runs.size(), 3u);
  BatchOptions opt{dir / "out", 1, {}, true, nullptr};
  const BatchOutcome o = run_batch(plan, opt);
  ASSERT_EQ(o.failed, 0u);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlanCost c = project_share(plan, {i});
    const fs::path run = dir / "out" / "runs" / plan.runs[i].id;
    EXPECT_EQ(static_cast<double>(lines_of(run / "timeseries.csv")), c.total.log_rows + 1) << i;
    EXPECT_EQ(static_cast<double>(lines_of(run / "replay.csv")), c.total.log_rows + 1) << i;
    const auto real = static_cast<double>(fs::file_size(run / "timeseries.csv") +
                                          fs::file_size(run / "replay.csv"));
    const double projected = c.total.timeseries_bytes + c.total.replay_bytes;
    EXPECT_LE(real, projected) << plan.runs[i].id;
    EXPECT_GE(real, 0.5 * projected) << plan.runs[i].id;
    EXPECT_LE(
        static_cast<double>(fs::file_size(run / "summary.json") + fs::file_size(run / "road.json")),
        kSmallFilesBytes)
        << plan.runs[i].id;
  }
}

}  // namespace
}  // namespace wheeltwin::batch
