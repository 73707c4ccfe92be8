// The twin's step loop: determinism, divergence reporting, allocation-free stepping, and the
// dissertation cases it must reproduce.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "scratch_files.hpp"
#include "wheeltwin/contact/native_friction.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/run/summary_metrics.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/sim/twin_loop.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace {

namespace fs = std::filesystem;
namespace run = wheeltwin::run;
namespace scenario = wheeltwin::scenario;
using wheeltwin::testing::absolute;

const fs::path kRoot = WHEELTWIN_SOURCE_DIR;

using wheeltwin::sim_testing::slurp;
using wheeltwin::sim_testing::temp_dir;

scenario::Scenario short_t41(double duration_s) {
  scenario::Scenario s =
      scenario::load_scenario(kRoot / "scenarios/dissertation/T4.1_circle_no_slip.yaml");
  s.duration_s = duration_s;
  return s;
}

TEST(StepLoop, SameScenarioGivesByteIdenticalTimeseries) {
  const scenario::Scenario s = short_t41(4.0);
  const fs::path a = temp_dir("det_a"), b = temp_dir("det_b");
  run::write_run_outputs(a, s, run::run_scenario(s));
  run::write_run_outputs(b, s, run::run_scenario(s));
  const std::string ta = slurp(a / "timeseries.csv"), tb = slurp(b / "timeseries.csv");
  ASSERT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(slurp(a / "replay.csv"), slurp(b / "replay.csv"));
}

TEST(StepLoop, ExplodingJointSpringIsReportedDivergedWithItsCause) {
  // an absurdly stiff spring on a wheel joint: explicit Euler blows up within a few steps
  std::string xml = slurp(kRoot / "models/wheelchair.xml");
  const std::regex joint(R"((<joint[^>]*name="wheel_right_joint"))");
  xml = std::regex_replace(xml, joint, "$1 stiffness=\"1e9\"");
  ASSERT_NE(xml.find("stiffness=\"1e9\""), std::string::npos);
  const fs::path dir = temp_dir("diverge");
  const fs::path model =
      kRoot / "models" / (".test-unstable-" + std::to_string(::getpid()) + ".xml");
  { std::ofstream(model) << xml; }
  std::ofstream(dir / "s.yaml") << "name: unstable\nduration_s: 2\nmodel: " << model.string()
                                << "\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"
                                   "reference: {type: constant, v_mps: 0.5}\n";
  const scenario::Scenario s = scenario::load_scenario(dir / "s.yaml");
  run::RunResult r = run::run_scenario(s);
  fs::remove(model);
  EXPECT_EQ(r.status, run::RunStatus::kDiverged);
  EXPECT_NE(r.cause.find("mjWARN_BAD"), std::string::npos) << r.cause;
  EXPECT_LT(r.t_end_s, 2.0);
  // what was computed before the divergence is kept and written
  run::write_run_outputs(dir / "out", s, r);
  EXPECT_NE(slurp(dir / "out/summary.json").find("\"diverged\""), std::string::npos);
}

TEST(StepLoop, SummaryHoldsEveryTableMetricOnceUnderItsNameWithTheRunsValues) {
  const scenario::Scenario s = short_t41(0.5);
  const run::RunResult r = run::run_scenario(s);
  ASSERT_EQ(r.status, run::RunStatus::kOk) << r.cause;
  const fs::path dir = temp_dir("summary-metrics");
  run::write_run_outputs(dir / "out", s, r);
  const nlohmann::json metrics = nlohmann::json::parse(slurp(dir / "out/summary.json"))["metrics"];
  std::set<std::string> names;
  for (const run::SummaryMetric& m : run::summary_metrics()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name << " twice in the table";
    EXPECT_NE(std::string(m.unit), "") << m.name;
    ASSERT_TRUE(metrics.contains(m.name)) << m.name;
    EXPECT_EQ(run::find_summary_metric(m.name), &m);
  }
  EXPECT_EQ(metrics.size(), names.size());
  // values as the run holds them, counts as integers
  EXPECT_EQ(metrics["rms_position_error_m"].get<double>(), r.metrics.rms_position_error_m);
  EXPECT_EQ(metrics["sim_time_s"].get<double>(), r.t_end_s);
  EXPECT_TRUE(metrics["control_errors"].is_number_integer());
  EXPECT_EQ(metrics["control_errors"].get<long>(), r.control_errors);
}

TEST(StepLoop, PhysicsAndControlStepsAllocateNothingAfterSetUp) {
  const scenario::Scenario s = short_t41(1.0);
  const wheeltwin::model::ChairModel chair =
      wheeltwin::model::load_chair_model(s.model, run::plant_changes(s));
  wheeltwin::sim::Simulation sim(chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair),
                                 {});
  wheeltwin::control::ControlLoop ctl;
  wheeltwin::control::LoopConfig lc;
  lc.platform = chair.platform;
  ASSERT_EQ(ctl.configure(lc, "kanayama", {}), wheeltwin::control::Status::kOk);
  const auto ref = run::make_reference(s);
  run::Recorder rec;
  rec.reserve(2000, chair.model->nq);
  ASSERT_TRUE(sim.reset(1.0, 1.0, 0.0).ok);
  // warm-up, then count
  wheeltwin::sim::run_twin(sim, ctl, *ref, {0.05, 200.0, 100.0}, rec);
  ASSERT_TRUE(sim.reset(1.0, 1.0, 0.0).ok);
  wheeltwin::testing::AllocationCounter count;
  const auto result = wheeltwin::sim::run_twin(sim, ctl, *ref, {1.0, 200.0, 100.0}, rec);
  EXPECT_EQ(count.count(), 0u);
  EXPECT_FALSE(result.diverged);
  EXPECT_EQ(result.control_steps, 201);
}

TEST(DissertationCases, T41TracksWithinFiveCentimetresAndThreeDegreesFromSixSeconds) {
  const scenario::Scenario s =
      scenario::load_scenario(kRoot / "scenarios/dissertation/T4.1_circle_no_slip.yaml");
  const run::RunResult r = run::run_scenario(s);
  ASSERT_EQ(r.status, run::RunStatus::kOk) << r.cause;
  double pos = 0, th = 0;
  for (const run::Row& row : r.recorder.rows()) {
    if (row.t_s < 6.0) continue;
    pos = std::max(pos, row.pos_err_m);
    th = std::max(th, std::abs(row.error.z()));
  }
  EXPECT_LT(pos, 0.05);
  EXPECT_LT(th, 3.0 * M_PI / 180.0);
}

TEST(DissertationCases, E91ReachesPointTwoMetresPerSecondWithinFourSecondsAndStaysWithin004) {
  const scenario::Scenario s =
      scenario::load_scenario(kRoot / "scenarios/dissertation/E9.1_straight_0p2.yaml");
  const run::RunResult r = run::run_scenario(s);
  ASSERT_EQ(r.status, run::RunStatus::kOk) << r.cause;
  for (const run::Row& row : r.recorder.rows()) {
    if (row.t_s >= 4.0) {
      EXPECT_WITHIN(row.eta.x(), 0.2, absolute(0.04)) << "t = " << row.t_s;
    }
  }
}

TEST(StepLoop, ChairAtRestStaysAtRestUnderTheController) {
  scenario::Scenario s = short_t41(10.0);
  s.reference.kind = scenario::HoldReference{s.initial_pose};
  const run::RunResult r = run::run_scenario(s);
  ASSERT_EQ(r.status, run::RunStatus::kOk);
  EXPECT_WITHIN(r.recorder.rows().back().pos_err_m, 0.0, absolute(1e-3));
}

}  // namespace

namespace {

TEST(StepLoop, SkippingTheSensorStageLeavesTheStateBitIdentical) {
  const auto chair = wheeltwin::model::load_chair_model(kRoot / "models/wheelchair.xml");
  wheeltwin::sim::Simulation a(chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair),
                               {});
  wheeltwin::sim::Simulation b(chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair),
                               {});
  ASSERT_TRUE(a.reset(0.0, 0.0, 0.3).ok);
  ASSERT_TRUE(b.reset(0.0, 0.0, 0.3).ok);
  for (int k = 0; k < 2000; ++k) {
    const double tau = 10.0 * std::sin(0.01 * k);
    ASSERT_TRUE(a.step(tau, 0.5 * tau, true).ok);
    ASSERT_TRUE(b.step(tau, 0.5 * tau, k % 5 == 4).ok);
  }
  const int nq = chair.model->nq, nv = chair.model->nv;
  EXPECT_EQ(0, std::memcmp(a.data()->qpos, b.data()->qpos, sizeof(mjtNum) * nq));
  EXPECT_EQ(0, std::memcmp(a.data()->qvel, b.data()->qvel, sizeof(mjtNum) * nv));
  // the last step of b computed its sensors: the readings agree too
  EXPECT_EQ(0, std::memcmp(a.data()->sensordata, b.data()->sensordata,
                           sizeof(mjtNum) * chair.model->nsensordata));
}

}  // namespace
