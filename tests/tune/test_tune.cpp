// Gain tuning: located errors in tuning files, reproducible searches, best gains usable as
// a scenario's controller.gains, and an objective that follows the metrics.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/testing/tolerance.hpp"
#include "wheeltwin/tune/tuner.hpp"

namespace wheeltwin::tune {
namespace {

using batch::testing::fresh_dir;
using batch::testing::straight_scenario;
using batch::testing::write_file;
using wheeltwin::testing::absolute;
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path tuning_file(const fs::path& dir, const std::string& algorithm, int budget) {
  write_file(dir, "set.yaml",
             straight_scenario("sweep:\n  initial_pose.y_m: [0.05, -0.05]\n", 0.6));
  write_file(dir, "held.yaml", straight_scenario("", 0.6));
  return write_file(dir, "tune.yaml",
                    "name: tiny\nscenarios: [set.yaml]\nheld_out: held.yaml\n"
                    "gains:\n  k_y: {min: 0.5, max: 20}\n  k_th: {min: 0.5, max: 20}\n"
                    "objective: {position_rms: 1, heading_rms: 0.1, divergence: 10}\n"
                    "algorithm: " +
                        algorithm + "\nbudget: " + std::to_string(budget) + "\nseed: 5\n");
}

TEST(TuneSpec, UnknownGainsAndBadBoundsAreLocatedErrors) {
  const auto dir = fresh_dir("tune_bad");
  tuning_file(dir, "sbplx", 3);
  const auto f = write_file(dir, "bad.yaml",
                            "name: bad\nscenarios: [set.yaml]\ngains:\n  k_q: {min: 1, max: 2}\n"
                            "  k_y: {min: 3, max: 1}\nalgorithm: newton\n");
  try {
    load_tune_spec(f);
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:6:12: algorithm = newton"), std::string::npos) << what;
  }
  const auto g = write_file(dir, "bad2.yaml",
                            "name: bad\nscenarios: [set.yaml]\ngains:\n  k_q: {min: 1, max: 2}\n"
                            "  k_y: {min: 3, max: 1}\n");
  try {
    load_tune_spec(g);
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    ASSERT_EQ(e.issues().size(), 2u) << e.what();
    EXPECT_EQ(e.issues()[0].key_path, "gains.k_q");
    EXPECT_EQ(e.issues()[0].line, 4);
    EXPECT_EQ(e.issues()[1].key_path, "gains.k_y");
  }
}

TEST(Tune, TheSearchIsReproducibleFromItsSeedAndWritesEveryEvaluation) {
  const auto dir = fresh_dir("tune_repro");
  const TuneSpec spec = load_tune_spec(tuning_file(dir, "crs2", 4));
  ASSERT_EQ(spec.tuning.runs.size(), 2u);
  const TuneResult a = tune(spec, 2, {});
  const TuneResult b = tune(spec, 1, {});
  ASSERT_EQ(a.history.size(), 4u);
  write_tune_outputs(dir / "a", spec, a);
  write_tune_outputs(dir / "b", spec, b);
  EXPECT_EQ(read(dir / "a" / "history.csv"), read(dir / "b" / "history.csv"));
  const std::string h = read(dir / "a" / "history.csv");
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), 5);
  // the best is the lowest objective of the history and at most the default's
  double lowest = a.history.front().score.objective;
  for (const Evaluation& e : a.history) lowest = std::min(lowest, e.score.objective);
  EXPECT_EQ(a.best_objective, lowest);
  EXPECT_WITHIN(a.tuned_tuning.objective, a.best_objective, absolute(1e-12));
  EXPECT_GT(a.default_held_out.runs, 0u);
  const std::string report = read(dir / "a" / "report.md");
  EXPECT_NE(report.find("## Held-out set"), std::string::npos);
  // one row per run, named by its file and sweep values, with its status under both gain sets
  EXPECT_NE(report.find("| set initial_pose.y_m=0.05 | ok |"), std::string::npos) << report;
  EXPECT_NE(report.find("| set initial_pose.y_m=-0.05 | ok |"), std::string::npos) << report;
  EXPECT_NE(report.find("| held | ok |"), std::string::npos) << report;
  ASSERT_EQ(a.tuned_tuning.per_run.size(), 2u);
  EXPECT_WITHIN(a.tuned_tuning.per_run[0].cost + a.tuned_tuning.per_run[1].cost,
                2.0 * a.tuned_tuning.objective, absolute(1e-12));
}

TEST(Tune, BestGainsFileIsUsableAsAScenariosControllerGains) {
  const auto dir = fresh_dir("tune_gains");
  const TuneSpec spec = load_tune_spec(tuning_file(dir, "sbplx", 3));
  const TuneResult r = tune(spec, 2, {});
  write_tune_outputs(dir / "out", spec, r);
  // the file records its law, and a scenario names it as its controller.gains
  const std::string file = read(dir / "out" / "best_gains.yaml");
  EXPECT_NE(file.find("\nlaw: " + spec.law + "\ngains:\n"), std::string::npos) << file;
  std::string text = straight_scenario();
  const std::string marker = "  state_source: oracle\n";
  text.insert(text.find(marker) + marker.size(), "  gains: out/best_gains.yaml\n");
  const scenario::Scenario s = scenario::parse_scenario(text, "with_gains.yaml", dir);
  ASSERT_EQ(s.controller.gains.size(), 2u);
  EXPECT_WITHIN(s.controller.gains.at("k_y"), r.best_gains[0],
                wheeltwin::testing::Tolerance{1e-12, 1e-9});
  EXPECT_WITHIN(s.controller.gains.at("k_th"), r.best_gains[1],
                wheeltwin::testing::Tolerance{1e-12, 1e-9});
}

TEST(Tune, RunCostIsTheWeightedSumPlusTheDivergencePenalty) {
  run::RunResult r;
  r.metrics.rms_position_error_m = 0.2;
  r.metrics.rms_heading_error_rad = 0.1;
  r.metrics.control_energy_J = 50;
  r.metrics.torque_sign_changes_per_s = 4;
  r.metrics.torque_saturation_time_s = 0.5;
  const ObjectiveWeights w{1.0, 2.0, 0.01, 0.1, 3.0, 10.0};
  EXPECT_WITHIN(run_cost(r, w), 0.2 + 0.2 + 0.5 + 0.4 + 1.5, absolute(1e-12));
  r.status = run::RunStatus::kDiverged;
  EXPECT_WITHIN(run_cost(r, w), 0.2 + 0.2 + 0.5 + 0.4 + 1.5 + 10.0, absolute(1e-12));
}

}  // namespace
}  // namespace wheeltwin::tune

TEST(Tune, HeldOutIsWorseWhenMoreRunsFailEvenWithALowerObjective) {
  wheeltwin::tune::SetScore def, tuned;
  def.objective = 14.2;
  tuned.objective = 5.7;
  EXPECT_TRUE(wheeltwin::tune::not_worse(def, tuned));
  tuned.failed = 1;
  EXPECT_FALSE(wheeltwin::tune::not_worse(def, tuned));
  def.failed = 1;
  EXPECT_TRUE(wheeltwin::tune::not_worse(def, tuned));
  tuned.objective = 14.3;
  EXPECT_FALSE(wheeltwin::tune::not_worse(def, tuned));
}
