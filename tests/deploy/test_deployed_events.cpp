// Deployed runs say what the runtime did: the reference is checked against the runtime's
// limits before the run (a located error), every supervisor intervention is an event, and
// an intervention that no scripted fault explains makes the run `limited`.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "deploy_fixture.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/reference_builder.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::deploy {
namespace {

namespace fs = std::filesystem;
using wheeltwin::testing::absolute;

// a constant-speed run through SIL: v_mps against the default 1.0 m/s speed limit
scenario::Scenario constant_sil(double v_mps, const std::string& deploy_extra,
                                double duration_s = 3.0, const std::string& extra = "") {
  const std::string text = "name: events\nduration_s: " + std::to_string(duration_s) +
                           "\n"
                           "initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
                           "reference: {type: constant, v_mps: " +
                           std::to_string(v_mps) +
                           ", w_radps: 0.0}\n"
                           "controller: {type: kanayama, state_source: estimated}\n"
                           "road: {contact: lugre, theta: 1.0}\n"
                           "deploy: {mode: sil" +
                           deploy_extra + "}\n" + extra;
  return scenario::parse_scenario(text, "events.yaml",
                                  fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
}

const run::RunEvent* find_kind(const run::RunResult& r, const std::string& kind) {
  for (const run::RunEvent& e : r.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

TEST(DeployedFeasibility, AReferenceBeyondTheSpeedLimitIsALocatedErrorNamingInstantAndLimit) {
  const scenario::Scenario s = constant_sil(1.2, "");
  try {
    require_feasible(s);
    FAIL() << "no error";
  } catch (const input::SetupError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("events.yaml:4"), std::string::npos) << m;  // the reference key's line
    EXPECT_NE(m.find("t = 0.000 s"), std::string::npos) << m;
    EXPECT_NE(m.find("safety.speed_limit_mps = 1"), std::string::npos) << m;
    EXPECT_NE(m.find("allow_limited"), std::string::npos) << m;
  }
}

TEST(DeployedFeasibility, AStartFromRestIsARampNotAnInfeasibility) {
  // 0.5 m/s from rest at the 1 m/s^2 limit: caught up after 0.5 s, then within every limit
  const scenario::Scenario s = constant_sil(0.5, "");
  EXPECT_NO_THROW(require_feasible(s));
  auto built = scenario::build_reference(deployed_reference(s), s.initial_pose);
  ASSERT_TRUE(built.ok());
  const Feasibility f = check_feasibility(s, *built.value());
  EXPECT_TRUE(f.ok) << f.what;
  EXPECT_WITHIN(f.start_ramp_end_s, 0.5, absolute(0.0051));
  // the lag v^2 / (2 a) = 0.125 m, to one period's step
  EXPECT_WITHIN(f.start_ramp_lag_m, 0.125, absolute(0.0051));
}

TEST(DeployedFeasibility, AYawAccelerationStepAfterTheStartIsInfeasible) {
  // a sequence-free check on the supervisor's rule: w steps by 0.5 rad/s at t = 1 s, far
  // beyond 2 rad/s^2 over one 5 ms period
  struct Step final : control::ReferenceTrajectory {
    control::Reference at(double t) const noexcept override {
      control::Reference r;
      r.eta = {0.0, t >= 1.0 ? 0.5 : 0.0};
      return r;
    }
  } step;
  const runtime::RuntimeConfig config = runtime::load_config(default_config_path().string());
  const Feasibility f = check_feasibility(step, 2.0, 200.0, config, Eigen::Vector3d::Zero(), true);
  ASSERT_FALSE(f.ok);
  EXPECT_EQ(f.limit, "safety.yaw_accel_limit_radps2");
  EXPECT_WITHIN(f.t_s, 1.0, absolute(1e-9));
  EXPECT_WITHIN(f.value, 100.0, absolute(1e-6));  // 0.5 rad/s in 5 ms
}

scenario::Scenario far_hold(const std::string& command) {
  const std::string text =
      "name: far-hold\nduration_s: 2\n"
      "initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
      "reference: {type: hold, pose: {x_m: 4.2, y_m: 0.0, heading_deg: 0}}\n"
      "controller: {type: kanayama, state_source: estimated}\n"
      "road: {contact: lugre, theta: 1.0}\n"
      "deploy: {mode: sil" +
      command + "}\n";
  return scenario::parse_scenario(text, "far.yaml", fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
}

TEST(DeployedFeasibility, AHoldAtAnotherPoseCannotBeReachedByVelocityCommands) {
  // the showcase ramp climb holds a pose 4.2 m away: its speeds are zero, so the runtime,
  // which receives only speeds, would stand still (it did, and the run ended ok)
  const scenario::Scenario s = far_hold(", command: velocity");
  auto built = scenario::build_reference(deployed_reference(s), s.initial_pose);
  ASSERT_TRUE(built.ok());
  const Feasibility f = check_feasibility(s, *built.value());
  ASSERT_FALSE(f.ok);
  EXPECT_EQ(f.limit, "velocity-command mode");
  EXPECT_WITHIN(f.value, 4.2, absolute(1e-9));
  EXPECT_THROW(require_feasible(s), input::SetupError);
}

TEST(DeployedFeasibility, AHoldAtAnotherPoseIsFollowedInTrajectoryMode) {
  // the runtime receives the pose itself: the same hold passes (trajectory is the default)
  const scenario::Scenario s = far_hold("");
  auto built = scenario::build_reference(deployed_reference(s), s.initial_pose);
  ASSERT_TRUE(built.ok());
  const Feasibility f = check_feasibility(s, *built.value());
  EXPECT_TRUE(f.ok) << f.what;
  EXPECT_NO_THROW(require_feasible(s));
}

scenario::Scenario garbage_commands(const std::string& command) {
  const std::string text =
      "name: garbage\nduration_s: 2\n"
      "initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
      "reference: {type: constant, v_mps: 0.3}\n"
      "controller: {type: kanayama, state_source: estimated}\n"
      "road: {contact: lugre, theta: 1.0}\n"
      "deploy: {mode: sil" +
      command +
      "}\n"
      "faults:\n  - {target: command, kind: garbage, start_s: 1.0}\n";
  return scenario::parse_scenario(text, "garbage.yaml",
                                  fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
}

TEST(DeployedCommandMode, ScenariosStreamTheTrajectoryUnlessACommandFaultAltersVelocityCommands) {
  using scenario::DeployCommand;
  EXPECT_EQ(command_mode(far_hold("")), DeployCommand::kTrajectory);
  EXPECT_EQ(command_mode(far_hold(", command: velocity")), DeployCommand::kVelocity);
  EXPECT_EQ(command_mode(garbage_commands("")), DeployCommand::kVelocity);
  try {
    garbage_commands(", command: trajectory");
    ADD_FAILURE() << "a garbage command fault accepted in trajectory mode";
  } catch (const input::SetupError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("garbage.yaml:7"), std::string::npos) << m;
    EXPECT_NE(m.find("deploy.command"), std::string::npos) << m;
    EXPECT_NE(m.find("garbage"), std::string::npos) << m;
  }
}

TEST(DeployedEvents, ASpeedBeyondTheLimitRunAnywayIsLimitedWithTheRejectionAsEvent) {
  // the case: 1.2 m/s against speed_limit_mps 1.0 used to end ok and exit 0
  const scenario::Scenario s = constant_sil(1.2, ", allow_limited: true");
  const run::RunResult r = run::run_scenario(s);
  EXPECT_EQ(r.status, run::RunStatus::kLimited) << r.cause;
  EXPECT_NE(r.cause.find("command_out_of_range"), std::string::npos) << r.cause;
  const run::RunEvent* e = find_kind(r, "command_out_of_range");
  ASSERT_NE(e, nullptr);
  EXPECT_WITHIN(e->t_s, 0.0, absolute(1e-9));
  EXPECT_TRUE(e->explained_by.empty());
  EXPECT_NE(e->cause.find("speed_limit_mps = 1"), std::string::npos) << e->cause;
  ASSERT_NE(find_kind(r, "watchdog_stop"), nullptr);
  // summary.json lists the events
  const nlohmann::json j = run::summary_json(s, r);
  EXPECT_EQ(j["status"], "limited");
  ASSERT_TRUE(j["events"].is_array());
  EXPECT_GE(j["events"].size(), 2u);
  EXPECT_EQ(j["events"][0]["kind"].get<std::string>().empty(), false);
}

TEST(DeployedEvents, AScriptedCommandLossExplainsItsWatchdogStopAndTheRampBack) {
  const scenario::Scenario s = constant_sil(
      0.5, "", 4.0, "faults:\n  - {target: command, kind: off, start_s: 1.5, duration_s: 0.5}\n");
  const run::RunResult r = run::run_scenario(s);
  EXPECT_EQ(r.status, run::RunStatus::kOk) << r.cause;
  const run::RunEvent* w = find_kind(r, "watchdog_stop");
  ASSERT_NE(w, nullptr);
  EXPECT_NE(w->explained_by.find("fault command.off"), std::string::npos) << w->explained_by;
  for (const run::RunEvent& e : r.events) EXPECT_FALSE(e.explained_by.empty()) << describe(e);
  // the start ramp and the ramp back after the stop are clip events, both explained
  EXPECT_GE(std::count_if(r.events.begin(), r.events.end(),
                          [](const run::RunEvent& e) { return e.kind == "accel_clipped"; }),
            2);
}

TEST(DeployedEvents, AnAccelerationJumpAfterTheStartIsAnUnexplainedClip) {
  // 0.3 m/s, then a step to 0.8 m/s at 1.5 s: clipped by accel_limit_mps2, no fault
  const std::string text =
      "name: jump\nduration_s: 3\n"
      "initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
      "reference:\n  type: sequence\n  steps:\n"
      "    - {constant: {v_mps: 0.3, w_radps: 0.0, duration_s: 1.5}}\n"
      "    - {constant: {v_mps: 0.8, w_radps: 0.0, duration_s: 1.5}}\n"
      "controller: {type: kanayama, state_source: estimated}\n"
      "road: {contact: lugre, theta: 1.0}\n"
      "deploy: {mode: sil, allow_limited: true}\n";
  const scenario::Scenario s =
      scenario::parse_scenario(text, "jump.yaml", fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
  const run::RunResult r = run::run_scenario(s);
  EXPECT_EQ(r.status, run::RunStatus::kLimited) << r.cause;
  EXPECT_NE(r.cause.find("accel_clipped"), std::string::npos) << r.cause;
}

}  // namespace
}  // namespace wheeltwin::deploy
