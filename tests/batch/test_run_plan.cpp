// Sweep and Monte Carlo expansion: counts, order, values, stable ids, located errors.
#include <gtest/gtest.h>

#include <set>

#include "test_support.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::batch {
namespace {

using testing::fresh_dir;
using testing::straight_scenario;
using testing::write_file;
using wheeltwin::testing::absolute;

TEST(RunPlan, SweepIsTheCartesianProductFirstKeyOutermost) {
  const auto dir = fresh_dir("product");
  const auto f =
      write_file(dir, "s.yaml",
                 straight_scenario("sweep:\n  reference.v_mps: [0.1, 0.2]\n"
                                   "  controller.gains.k_x: {from: 1, to: 3, step: 1}\n"));
  const auto runs = expand_file(f);
  ASSERT_EQ(runs.size(), 6u);
  const double v[] = {0.1, 0.1, 0.1, 0.2, 0.2, 0.2};
  const double kx[] = {1, 2, 3, 1, 2, 3};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].point, static_cast<int>(i));
    EXPECT_EQ(runs[i].sample, -1);
    EXPECT_DOUBLE_EQ(std::get<scenario::ConstantReference>(runs[i].scenario.reference.kind).v_mps,
                     v[i]);
    EXPECT_DOUBLE_EQ(runs[i].scenario.controller.gains.at("k_x"), kx[i]);
    ASSERT_EQ(runs[i].sweep_values.size(), 2u);
    EXPECT_EQ(runs[i].sweep_values[0].first, "reference.v_mps");
  }
}

TEST(RunPlan, ZippedGroupsAdvanceTogetherAndRangesByCountIncludeBothEnds) {
  const auto dir = fresh_dir("zip");
  const auto f = write_file(
      dir, "s.yaml",
      straight_scenario(
          "sweep:\n  zip:\n    - {initial_pose.x_m: [0, 1, 2], initial_pose.y_m: [5, 6, 7]}\n"
          "  plant.occupant_kg: {from: 60, to: 100, count: 3}\n"));
  const auto runs = expand_file(f);
  ASSERT_EQ(runs.size(), 9u);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const double x = static_cast<double>(i / 3);
    EXPECT_DOUBLE_EQ(runs[i].scenario.initial_pose.x_m, x);
    EXPECT_DOUBLE_EQ(runs[i].scenario.initial_pose.y_m, x + 5);
    EXPECT_DOUBLE_EQ(*runs[i].scenario.plant.occupant_kg, 60.0 + 20.0 * static_cast<double>(i % 3));
  }
}

TEST(RunPlan, IdsAreStableUniqueAndFollowTheResolvedContent) {
  const auto dir = fresh_dir("ids");
  const std::string text = straight_scenario("sweep:\n  reference.v_mps: [0.1, 0.2, 0.3]\n");
  const auto a = expand_file(write_file(dir, "a.yaml", text));
  const auto b = expand_file(write_file(dir, "b.yaml", text));
  std::set<std::string> ids;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);  // same content, other file name
    ids.insert(a[i].id);
    EXPECT_EQ(a[i].id.rfind("straight-", 0), 0u);
  }
  EXPECT_EQ(ids.size(), 3u);
  // the same run listed twice is planned once
  const RunPlan plan = make_plan({dir / "a.yaml", dir / "b.yaml"});
  EXPECT_EQ(plan.runs.size(), 3u);
  EXPECT_EQ(plan.duplicates.size(), 3u);
}

TEST(RunPlan, AnInvalidSweepValueIsReportedAtItsLineInTheOriginalFile) {
  const auto dir = fresh_dir("bad_value");
  // line 11: the sweep entry of duration_s; line 2: duration_s itself
  const auto f = write_file(dir, "s.yaml", straight_scenario("sweep:\n  duration_s: [1, -2]\n"));
  try {
    expand_file(f);
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    const input::Issue& i = e.issues()[0];
    EXPECT_EQ(i.key_path, "duration_s");
    EXPECT_EQ(i.value, "-2");
    EXPECT_EQ(i.line, 2);
    EXPECT_NE(i.rule.find("sweep point 1"), std::string::npos) << i.rule;
  }
}

TEST(RunPlan, AnUnknownSweptKeyIsReportedAtTheSweepEntry) {
  const auto dir = fresh_dir("bad_key");
  const auto f = write_file(dir, "s.yaml", straight_scenario("sweep:\n  road.thetta: [1, 2]\n"));
  try {
    expand_file(f);
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    ASSERT_FALSE(e.issues().empty());
    EXPECT_EQ(e.issues()[0].key_path, "road.thetta");
    EXPECT_EQ(e.issues()[0].line, 11);
  }
}

TEST(RunPlan, ThePlainLoaderSendsSweepsToBatch) {
  try {
    scenario::parse_scenario(straight_scenario("sweep:\n  reference.v_mps: [0.1]\n"), "x.yaml",
                             ".");
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("use wheeltwin batch"), std::string::npos) << e.what();
  }
}

TEST(RunPlan, MonteCarloSamplesAreReproducibleFromTheSeedAndFollowTheirDistributions) {
  const auto dir = fresh_dir("mc");
  auto text = [](int seed) {
    return straight_scenario("monte_carlo:\n  seed: " + std::to_string(seed) +
                             "\n  count: 400\n  vary:\n"
                             "    plant.occupant_kg: {uniform: [60, 100]}\n"
                             "    initial_pose.x_m: {normal: [1.0, 0.5], clamp: [0, 2]}\n"
                             "    controller.state_source: {choice: [oracle, estimated]}\n");
  };
  const auto a = expand_file(write_file(dir, "a.yaml", text(3)));
  const auto b = expand_file(write_file(dir, "b.yaml", text(3)));
  const auto c = expand_file(write_file(dir, "c.yaml", text(4)));
  ASSERT_EQ(a.size(), 400u);
  double sum_m = 0, sum_x = 0, sum_x2 = 0;
  int oracle = 0, differs = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].sample_values, b[i].sample_values);
    differs += a[i].sample_values != c[i].sample_values;
    const double m = *a[i].scenario.plant.occupant_kg, x = a[i].scenario.initial_pose.x_m;
    EXPECT_GE(m, 60.0);
    EXPECT_LT(m, 100.0);
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 2.0);
    sum_m += m;
    sum_x += x;
    sum_x2 += (x - 1.0) * (x - 1.0);
    oracle += a[i].scenario.controller.state_source == control::StateSource::kOracle;
  }
  EXPECT_EQ(differs, 400);
  // sample statistics: 400 samples give standard errors of 0.6 kg, 0.025 m and 10 draws
  EXPECT_WITHIN(sum_m / 400, 80.0, absolute(3.0));
  EXPECT_WITHIN(sum_x / 400, 1.0, absolute(0.1));
  EXPECT_WITHIN(std::sqrt(sum_x2 / 400), 0.5, absolute(0.1));  // clamping at 2 sigma trims a little
  EXPECT_WITHIN(oracle, 200, absolute(50));
}

TEST(RunPlan, SweepPointsEachGetTheSameMonteCarloSamples) {
  const auto dir = fresh_dir("mc_sweep");
  const auto f = write_file(dir, "s.yaml",
                            straight_scenario("sweep:\n  reference.v_mps: [0.1, 0.2]\n"
                                              "monte_carlo:\n  seed: 1\n  count: 3\n  vary:\n"
                                              "    plant.occupant_kg: {uniform: [60, 100]}\n"));
  const auto runs = expand_file(f);
  ASSERT_EQ(runs.size(), 6u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(runs[k].point, 0);
    EXPECT_EQ(runs[3 + k].point, 1);
    EXPECT_EQ(runs[k].sample, k);
    EXPECT_EQ(runs[k].sample_values, runs[3 + k].sample_values);
  }
}

TEST(RunPlan, MalformedFamiliesAreLocatedErrors) {
  const auto dir = fresh_dir("malformed");
  for (const char* extra :
       {"sweep:\n  reference.v_mps: []\n", "sweep:\n  reference.v_mps: {from: 1, to: 0, step: 1}\n",
        "sweep:\n  zip:\n    - {initial_pose.x_m: [0, 1], initial_pose.y_m: [0]}\n",
        "monte_carlo:\n  count: 2\n  vary:\n    road.friction: {gamma: [1, 2]}\n"}) {
    const auto f = write_file(dir, "s.yaml", straight_scenario(extra));
    try {
      expand_file(f);
      ADD_FAILURE() << "expected a validation error for " << extra;
    } catch (const input::SetupError& e) {
      EXPECT_GE(e.issues().front().line, 10) << e.what();
    }
  }
}

TEST(RunPlan, AThousandRunFileWhoseBaseScenarioIsInvalidIsRejectedAfterOneParse) {
  // every sample repeats the base scenario's error: one parse of the text, one check of the
  // base and one of the first sample, and the error once, at its line
  const auto dir = fresh_dir("base_error");
  const auto f = write_file(dir, "s.yaml",
                            straight_scenario("bogus_key: 1\nmonte_carlo:\n  seed: 1\n  count: "
                                              "1000\n  vary:\n"
                                              "    plant.occupant_kg: {uniform: [60, 100]}\n"));
  ExpandStats work;
  try {
    expand_file(f, {}, &work);
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << e.what();
    EXPECT_EQ(e.issues()[0].key_path, "bogus_key");
    EXPECT_EQ(e.issues()[0].line, 10);
    EXPECT_NE(e.issues()[0].rule.find("unknown key"), std::string::npos) << e.what();
  }
  EXPECT_EQ(work.documents_parsed, 1u);
  EXPECT_EQ(work.scenarios_checked, 2u);
}

TEST(RunPlan, ErrorsThatDependOnTheSweptValuesAreReportedForEveryFailingPoint) {
  // the base (duration 0.5 s) is valid: each failing point is checked and reported
  const auto dir = fresh_dir("point_errors");
  const auto f =
      write_file(dir, "s.yaml", straight_scenario("sweep:\n  duration_s: [-1, 1, -2, -3]\n"));
  ExpandStats work;
  try {
    expand_file(f, {}, &work);
    FAIL() << "expected a validation error";
  } catch (const input::SetupError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_NE(e.issues()[0].rule.find("sweep point 0"), std::string::npos) << e.what();
    EXPECT_NE(e.issues()[2].rule.find("sweep point 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(work.documents_parsed, 4u);
  EXPECT_EQ(work.scenarios_checked, 5u);
}

TEST(RunPlan, AnInvalidBaseScenarioThatEverySweepPointRepairsExpands) {
  // the base's expectation window starts after its end; every swept duration holds it
  const auto dir = fresh_dir("base_repaired");
  const auto f = write_file(
      dir, "s.yaml",
      straight_scenario(
          "expect: {from_s: 2, position_error_below_m: 1}\nsweep:\n  duration_s: [3, 4]\n"));
  ExpandStats work;
  const auto runs = expand_file(f, {}, &work);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_DOUBLE_EQ(runs[1].scenario.duration_s, 4.0);
  EXPECT_EQ(work.documents_parsed, 2u);
  EXPECT_EQ(work.scenarios_checked, 3u);
}

}  // namespace
}  // namespace wheeltwin::batch

TEST(RunPlan, EveryBundledBatchFileExpands) {
  // every scenario file outside tuning/ (tuning sets are read by the tune tests), sweeps and
  // Monte Carlo included, expands into runs without an error
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(WHEELTWIN_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().string().find("/tuning/") != std::string::npos) continue;
    std::size_t runs = 0;
    EXPECT_NO_THROW(runs = wheeltwin::batch::make_plan({entry.path()}).runs.size()) << entry.path();
    EXPECT_GE(runs, 1u) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 20);
}
