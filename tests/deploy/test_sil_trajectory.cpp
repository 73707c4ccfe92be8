// SIL in trajectory mode: the host streams the reference, the runtime's law follows the path,
// so a deployed run tracks like the undeployed one (issue 17: within 10 % or 1 cm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "deploy_fixture.hpp"
#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/deploy/deployed_driver.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/deploy/sil_runtime.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::deploy {
namespace {

namespace fs = std::filesystem;
using wheeltwin::testing::absolute;

// the target: within 10 % of the undeployed figure, or 1 cm
double allowed(double undeployed_m) {
  return std::max(0.1 * undeployed_m, 0.01);
}

TEST(SilTrajectory, AShowcasePathDeployedTracksWithinTenPercentOrOneCentimetreOfTheUndeployedRun) {
  // go, stop, turn on the spot, go: every part of it within the runtime's limits
  scenario::Scenario s = scenario::load_scenario(fs::path(WHEELTWIN_SOURCE_DIR) /
                                                 "scenarios/showcase/go_stop_turn_go.yaml");
  const run::RunResult plain = run::run_scenario(s);
  ASSERT_EQ(plain.status, run::RunStatus::kOk) << plain.cause;
  s.deploy.mode = scenario::DeployMode::kSil;
  ASSERT_EQ(command_mode(s), scenario::DeployCommand::kTrajectory);
  ASSERT_NO_THROW(require_feasible(s));
  const run::RunResult sil = run::run_scenario(s);
  ASSERT_EQ(sil.status, run::RunStatus::kOk) << sil.cause;
  const run::Metrics& a = plain.metrics;
  const run::Metrics& b = sil.metrics;
  std::printf("go_stop_turn_go: final %.4f m undeployed, %.4f m SIL; RMS %.4f m, %.4f m\n",
              a.final_position_error_m, b.final_position_error_m, a.rms_position_error_m,
              b.rms_position_error_m);
  EXPECT_WITHIN(b.final_position_error_m, a.final_position_error_m,
                absolute(allowed(a.final_position_error_m)));
  EXPECT_WITHIN(b.rms_position_error_m, a.rms_position_error_m,
                absolute(allowed(a.rms_position_error_m)));
}

TEST(SilTrajectory, TheSameShowcasePathInVelocityModeEndsFarOff) {
  // the velocity-command mode kept for teleoperation: the runtime follows speeds only, so
  // the yaw the split friction causes is never corrected (0.50 m before this change)
  scenario::Scenario s = scenario::load_scenario(fs::path(WHEELTWIN_SOURCE_DIR) /
                                                 "scenarios/showcase/split_mu_straight.yaml");
  s.deploy.mode = scenario::DeployMode::kSil;
  s.deploy.command = scenario::DeployCommand::kVelocity;
  const run::RunResult sil = run::run_scenario(s);
  ASSERT_EQ(sil.status, run::RunStatus::kOk) << sil.cause;
  EXPECT_GT(sil.metrics.final_position_error_m, 0.1);
}

TEST(SilTrajectory, LoopAllocatesNothingAfterSetUp) {
  const scenario::Scenario s = testing::straight_scenario("sil", 2.0);
  const model::ChairModel plant = run::load_plant(s);
  sim::Simulation sim(plant, contact::make_contact_model(s.road, plant), sim::PhysicsSettings{});
  ASSERT_TRUE(sim.reset(0.0, 0.0, 0.0).ok);
  const auto reference = run::make_reference(s);
  SilRuntime sil;
  std::string error;
  ASSERT_TRUE(sil.configure(deployed_config(s), &error)) << error;
  const runtime::RuntimeConfig config = deployed_config(s);
  DeployedDriver driver(sim, ChairIoParams{config.motor, {}}, sil, nullptr);
  driver.stream_reference(reference.get(), Eigen::Vector3d::Zero(), 1.0 / s.controller.rate_hz);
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
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(sil.controller().following());
  EXPECT_EQ(sil.last_report().safety.faults & runtime::kFaultReferenceDry, 0u);
}

TEST(SilTrajectory, ASilentHostTripsTheWatchdogAfterTheCommandTimeoutWhateverTheHorizon) {
  // the host's frames lost from 1 s on: the buffer reaches 0.25 s ahead, yet the chair stops
  // after safety.command_timeout_s = 0.1 s, as in velocity mode
  const scenario::Scenario s = testing::straight_scenario(
      "sil", 3.0, "faults:\n  - {target: command, kind: \"off\", start_s: 1.0}\n");
  ASSERT_EQ(command_mode(s), scenario::DeployCommand::kTrajectory);
  const run::RunResult r = run::run_scenario(s);
  const run::RunEvent* stop = nullptr;
  for (const run::RunEvent& e : r.events) {
    if (e.kind == "watchdog_stop" && stop == nullptr) stop = &e;
  }
  ASSERT_NE(stop, nullptr) << r.cause;
  EXPECT_WITHIN(stop->t_s, 1.1, absolute(0.011));
  EXPECT_FALSE(stop->explained_by.empty());  // the scripted fault explains it
}

}  // namespace
}  // namespace wheeltwin::deploy
