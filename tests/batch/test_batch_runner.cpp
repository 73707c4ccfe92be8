// Running batches: the same results whatever the worker count, failed runs isolated,
// finished runs never repeated.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "wheeltwin/batch/batch_runner.hpp"
#include "wheeltwin/batch/executor.hpp"
#include "wheeltwin/batch/merge.hpp"

namespace wheeltwin::batch {
namespace {

using testing::fresh_dir;
using testing::straight_scenario;
using testing::write_file;
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunPlan small_plan(const fs::path& dir) {
  const auto f = write_file(dir, "s.yaml",
                            straight_scenario("sweep:\n  reference.v_mps: [0.2, 0.4]\n"
                                              "  controller.gains.k_x: [1, 3]\n",
                                              0.4));
  return make_plan({f});
}

TEST(BatchRunner, ResultsAreBitIdenticalWhateverTheNumberOfWorkers) {
  const auto dir = fresh_dir("jobs");
  const RunPlan plan = small_plan(dir);
  ASSERT_EQ(plan.runs.size(), 4u);
  BatchOptions one{dir / "one", 1, {}, true, nullptr};
  BatchOptions two{dir / "two", 2, {}, true, nullptr};
  const BatchOutcome a = run_batch(plan, one);
  const BatchOutcome b = run_batch(plan, two);
  EXPECT_EQ(a.ran, 4u);
  EXPECT_EQ(b.ran, 4u);
  EXPECT_EQ(a.failed, 0u);
  const std::string csv = read(dir / "one" / "results.csv");
  EXPECT_EQ(csv, read(dir / "two" / "results.csv"));
  EXPECT_EQ(read(dir / "one" / "points.csv"), read(dir / "two" / "points.csv"));
  for (const RunSpec& r : plan.runs) {
    EXPECT_EQ(read(dir / "one" / "runs" / r.id / "timeseries.csv"),
              read(dir / "two" / "runs" / r.id / "timeseries.csv"));
  }
  // 4 data rows and the header
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
}

TEST(BatchRunner, FinishedRunsAreSkippedAndHalfWrittenOnesRedone) {
  const auto dir = fresh_dir("resume");
  const RunPlan plan = small_plan(dir);
  BatchOptions opt{dir / "out", 2, {}, true, nullptr};
  run_batch(plan, opt);
  const std::string before = read(dir / "out" / "results.csv");
  // a half-written run: its summary is gone, a temporary file is left
  const fs::path half = dir / "out" / "runs" / plan.runs[2].id;
  fs::remove(half / "summary.json");
  write_file(half, "summary.json.tmp.123", "{\"sta");
  const auto kept_time =
      fs::last_write_time(dir / "out" / "runs" / plan.runs[0].id / "summary.json");
  const BatchOutcome again = run_batch(plan, opt);
  EXPECT_EQ(again.already_done, 3u);
  EXPECT_EQ(again.ran, 1u);
  EXPECT_FALSE(fs::exists(half / "summary.json.tmp.123"));
  EXPECT_EQ(fs::last_write_time(dir / "out" / "runs" / plan.runs[0].id / "summary.json"),
            kept_time);
  EXPECT_EQ(read(dir / "out" / "results.csv"), before);
}

TEST(BatchRunner, AFailedRunIsRecordedWithItsCauseAndTheOthersGoOn) {
  const auto dir = fresh_dir("failure");
  RunPlan plan = small_plan(dir);
  plan.runs[1].scenario.model = dir / "no_such_model.xml";
  BatchOptions opt{dir / "out", 2, {}, true, nullptr};
  const BatchOutcome o = run_batch(plan, opt);
  EXPECT_EQ(o.failed, 1u);
  const ResultsSet set = read_results_json(o.results_json);
  ASSERT_EQ(set.rows.size(), 4u);
  EXPECT_EQ(set.rows[1].status, "error");
  EXPECT_NE(set.rows[1].cause.find("no_such_model.xml"), std::string::npos) << set.rows[1].cause;
  for (std::size_t i : {0u, 2u, 3u}) EXPECT_EQ(set.rows[i].status, "ok") << i;
}

TEST(BatchRunner, ARunWhoseOutputsCannotBeWrittenIsAnErrorWithTheCauseAndTheBatchGoesOn) {
  // a file-size limit of 64 kB (EFBIG, as a full disk gives ENOSPC): the 3 s run's
  // timeseries.csv (about 140 kB) cannot be written, its short summary and the short runs can
  const auto dir = fresh_dir("output_error");
  const auto f = write_file(dir, "s.yaml",
                            straight_scenario("sweep:\n  duration_s: [0.4, 3, 0.5]\n"
                                              "  reference.v_mps: [0.2]\n",
                                              0.4));
  const RunPlan plan = make_plan({f});
  ASSERT_EQ(plan.runs.size(), 3u);
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  BatchOptions opt{dir / "out", 1, {}, true, nullptr};
  BatchOutcome o;
  EXPECT_NO_THROW(o = run_batch(plan, opt));
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(o.failed, 1u);
  const ResultsSet set = read_results_json(o.results_json);
  ASSERT_EQ(set.rows.size(), 3u);
  EXPECT_EQ(set.rows[0].status, "ok");
  EXPECT_EQ(set.rows[1].status, "error");
  EXPECT_NE(set.rows[1].cause.find("its outputs could not be written"), std::string::npos)
      << set.rows[1].cause;
  EXPECT_NE(set.rows[1].cause.find("timeseries.csv"), std::string::npos) << set.rows[1].cause;
  EXPECT_EQ(set.rows[2].status, "ok");
}

TEST(BatchRunner, ShardsWriteTheirOwnResultsAndMergeToTheWholeBatch) {
  const auto dir = fresh_dir("shards");
  const RunPlan plan = small_plan(dir);
  run_batch(plan, BatchOptions{dir / "whole", 2, {}, true, nullptr});
  for (int k = 0; k < 3; ++k)
    run_batch(plan, BatchOptions{dir / "split", 1, Shard{k, 3}, true, nullptr});
  std::vector<ResultsSet> sets;
  for (const auto& f : find_results_files({dir / "split"})) sets.push_back(read_results_json(f));
  ASSERT_EQ(sets.size(), 3u);
  const MergeOutcome m = merge_results(sets);
  EXPECT_TRUE(m.missing.empty());
  EXPECT_TRUE(m.duplicates.empty());
  EXPECT_EQ(results_csv(m.merged.rows), read(dir / "whole" / "results.csv"));
}

}  // namespace
}  // namespace wheeltwin::batch
