// SIL: the scenario loop through the chair runtime's own per-period code in process.
#include <gtest/gtest.h>

#include <cstdio>

#include "deploy_fixture.hpp"
#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/deploy/deployed_driver.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/deploy/sil_runtime.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::deploy {
namespace {

using testing::max_difference;
using testing::max_from;
using testing::straight_scenario;
using wheeltwin::testing::absolute;

TEST(Sil, TracksTheStraightThroughTheRuntime) {
  const scenario::Scenario s = straight_scenario("sil");
  const run::RunResult r = run::run_scenario(s);
  ASSERT_EQ(r.status, run::RunStatus::kOk) << r.cause;
  EXPECT_EQ(r.control_errors, 0);
  // the runtime tracks the host's speed commands, not the reference pose: its position
  // error is what odometry and the speed loops leave, a few millimetres
  const double pos = max_from(r, 0.0, [](const run::Row& w) { return w.pos_err_m; });
  const double speed =
      max_from(r, 0.0, [](const run::Row& w) { return w.eta.x() - w.ref.eta.x(); });
  const double heading = max_from(r, 0.0, [](const run::Row& w) { return w.error.z(); });
  std::printf("SIL straight: max position error %.4f m, speed error %.4f m/s, heading %.3f deg\n",
              pos, speed, heading * 57.29577951);
  EXPECT_LT(pos, 0.01);
  EXPECT_LT(speed, 0.02);
  EXPECT_LT(heading, 0.5 / 57.29577951);
  // and it ends where the reference ends, at rest
  const run::Row& last = r.recorder.rows().back();
  EXPECT_WITHIN(last.pose_P.x(), 1.2, absolute(0.02));
  EXPECT_WITHIN(last.eta.x(), 0.0, absolute(0.01));
}

TEST(Sil, SameScenarioGivesBitIdenticalRuns) {
  const scenario::Scenario s = straight_scenario("sil", 2.0);
  const run::RunResult a = run::run_scenario(s);
  const run::RunResult b = run::run_scenario(s);
  ASSERT_EQ(a.recorder.rows().size(), b.recorder.rows().size());
  EXPECT_EQ(max_difference(a, b, [](const run::Row& w) { return w.pose_P.x(); }), 0.0);
  EXPECT_EQ(max_difference(a, b, [](const run::Row& w) { return w.torque_Nm.x(); }), 0.0);
}

TEST(Sil, LoopAllocatesNothingAfterSetUp) {
  const scenario::Scenario s = straight_scenario("sil", 2.0);
  const model::ChairModel plant = run::load_plant(s);
  sim::Simulation sim(plant, contact::make_contact_model(s.road, plant), sim::PhysicsSettings{});
  ASSERT_TRUE(sim.reset(0.0, 0.0, 0.0).ok);
  const auto reference = run::make_reference(s);
  SilRuntime sil;
  std::string error;
  ASSERT_TRUE(sil.configure(deployed_config(s), &error)) << error;
  const runtime::RuntimeConfig config = deployed_config(s);
  DeployedDriver driver(sim, ChairIoParams{config.motor, {}}, sil, nullptr);
  ASSERT_TRUE(driver.prepare(&error)) << error;
  run::Recorder rec;
  rec.reserve(400, plant.model->nq);
  const sim::TwinSchedule schedule{s.duration_s, s.controller.rate_hz, s.log.rate_hz};
  sim::TwinResult tr;
  std::uint64_t allocations = 0;
  {
    wheeltwin::testing::AllocationCounter counter;
    tr = sim::run_twin(sim, driver, *reference, schedule, rec);
    allocations = counter.count();
  }
  EXPECT_FALSE(tr.diverged || tr.tipped || tr.aborted);
  EXPECT_EQ(tr.control_steps, 401);
  EXPECT_EQ(allocations, 0u);
}

TEST(Sil, SummaryRecordsTheDeployModeAndTheRuntimePlatform) {
  const scenario::Scenario s = straight_scenario("sil", 0.5);
  const run::RunResult r = run::run_scenario(s);
  ASSERT_EQ(r.status, run::RunStatus::kOk) << r.cause;
  const nlohmann::json j = run::summary_json(s, r);
  EXPECT_EQ(j["deploy"], "sil");
  // the runtime ran on chair/config/chair.yaml's platform (r 0.1697 m), not the model's own
  EXPECT_WITHIN(j["platform"]["r_m"].get<double>(), 0.1697, absolute(0.0));
}

}  // namespace
}  // namespace wheeltwin::deploy
