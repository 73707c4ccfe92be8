// A run that streams its log to its folder as it goes: the same files and metrics as a run
// kept in memory, no rows held, an allocation-free record(), and the rows so far kept when the
// run is stopped.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scratch_files.hpp"
#include "wheeltwin/run/csv_stream.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"

namespace {

namespace fs = std::filesystem;
namespace run = wheeltwin::run;
namespace scenario = wheeltwin::scenario;

const fs::path kRoot = WHEELTWIN_SOURCE_DIR;

using wheeltwin::sim_testing::slurp;
using wheeltwin::sim_testing::temp_dir;

// the summary without the wall-clock fields
nlohmann::json summary_of(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "summary.json"));
  j["metrics"].erase("wall_time_s");
  j["metrics"].erase("real_time_factor");
  return j;
}

TEST(StreamedRun, WritesTheSameFilesMetricsAndChecksAsARunKeptInMemory) {
  // a LuGre case with slip, a stop and expectations: every metric and check takes part
  scenario::Scenario s = scenario::load_scenario(kRoot / "scenarios/showcase/go_stop_turn_go.yaml");
  s.duration_s = 6.0;
  s.expect.from_s = 1.0;
  s.expect.position_error_below_m = 0.5;
  s.expect.speed_error_below_mps = 0.5;
  const fs::path kept = temp_dir("kept"), streamed = temp_dir("streamed");
  const run::RunResult a = run::run_scenario(s);
  run::RunOptions o;
  o.stream_dir = streamed;
  const run::RunResult b = run::run_scenario(s, o);
  EXPECT_FALSE(a.recorder.streaming());
  EXPECT_TRUE(b.recorder.streaming());
  run::write_run_outputs(kept, s, a);
  run::write_run_outputs(streamed, s, b);
  for (const char* f : {"timeseries.csv", "replay.csv", "road.json"}) {
    EXPECT_EQ(slurp(kept / f), slurp(streamed / f)) << f;
  }
  EXPECT_EQ(summary_of(kept), summary_of(streamed));
  // the in-memory rows give the same metrics through compute_metrics as the accumulator
  const run::Metrics m = run::compute_metrics(
      a.recorder.rows(), run::MetricLimits{.wheel_radius_m = a.nominal.r_m,
                                           .torque_limit_Nm = s.controller.torque_limit_Nm});
  // bit for bit, NaN (a metric that does not apply) as NaN
  const auto same = [](double x, double y) { return std::isnan(x) ? std::isnan(y) : x == y; };
  EXPECT_TRUE(same(m.stopping_distance_m, b.metrics.stopping_distance_m));
  EXPECT_TRUE(same(m.peak_jerk_mps3, b.metrics.peak_jerk_mps3));
  EXPECT_TRUE(same(m.control_energy_J, b.metrics.control_energy_J));
  EXPECT_TRUE(same(m.settle_time_0p1m_s, b.metrics.settle_time_0p1m_s));
  EXPECT_TRUE(same(m.peak_slip_ratio_r, b.metrics.peak_slip_ratio_r));
  ASSERT_EQ(b.checks.size(), 2u);
  EXPECT_EQ(run::evaluate_expectations(s.expect, a.recorder.rows())[0].measured,
            b.checks[0].measured);
  // nothing but the files: no temporary left
  for (const auto& e : fs::directory_iterator(streamed)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(StreamedRun, KeepsNoRowsInMemoryAndCountsThemAll) {
  scenario::Scenario s =
      scenario::load_scenario(kRoot / "scenarios/dissertation/T4.1_circle_no_slip.yaml");
  s.duration_s = 3.0;
  run::RunOptions o;
  o.stream_dir = temp_dir("norows");
  const run::RunResult r = run::run_scenario(s, o);
  EXPECT_TRUE(r.recorder.rows().empty());
  EXPECT_EQ(r.recorder.recorded(), 301u);  // 0 to 3 s at 100 Hz
  // before write_run_outputs the files are not in place under their names
  EXPECT_FALSE(fs::exists(o.stream_dir / "timeseries.csv"));
  run::write_run_outputs(o.stream_dir, s, r);
  std::ifstream f(o.stream_dir / "timeseries.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(f, line);) ++lines;
  EXPECT_EQ(lines, 302u);
}

TEST(StreamedRun, RecordAllocatesNothingWhileStreaming) {
  const fs::path dir = temp_dir("alloc");
  run::Recorder rec;
  rec.stream_to(dir, 100000, 9);
  const double q[9] = {1, 2, 3, 0.5, 0.5, 0.5, 0.5, 7, 8};
  wheeltwin::sim::Sample sample;
  sample.qpos = q;
  sample.nq = 9;
  wheeltwin::testing::AllocationCounter count;
  for (int i = 0; i < 20000; ++i) {  // several buffer flushes
    sample.t_s = 0.01 * i;
    rec.record(sample);
  }
  EXPECT_EQ(count.count(), 0u);
  rec.finish_stream(dir);
  EXPECT_GT(fs::file_size(dir / "replay.csv"), 20000u * 9u * 2u);
}

TEST(StreamedRun, AStoppedRunKeepsTheRowsLoggedSoFarAndSaysInterrupted) {
  scenario::Scenario s =
      scenario::load_scenario(kRoot / "scenarios/dissertation/T4.1_circle_no_slip.yaml");
  const std::atomic<bool> stop{true};  // as SIGINT sets it
  run::RunOptions o;
  o.stop = &stop;
  o.stream_dir = temp_dir("stopped");
  const run::RunResult r = run::run_scenario(s, o);
  EXPECT_EQ(r.status, run::RunStatus::kInterrupted);
  run::write_run_outputs(o.stream_dir, s, r);
  const std::string ts = slurp(o.stream_dir / "timeseries.csv");
  EXPECT_EQ(ts.rfind("t_s,ref_x_m,", 0), 0u);
  EXPECT_GE(std::count(ts.begin(), ts.end(), '\n'), 2);  // the header and a row at least
  EXPECT_NE(slurp(o.stream_dir / "summary.json").find("\"interrupted\""), std::string::npos);
}

TEST(StreamedRun, AStreamNotFinishedLeavesNoFileBehind) {
  const fs::path dir = temp_dir("unfinished");
  {
    run::CsvStream stream(dir / "timeseries.csv");
    stream.line_buffer() += "t_s\n";
    stream.commit_line();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(run::CsvStream(dir / "no_such_folder" / "x.csv"), std::runtime_error);
}

}  // namespace
