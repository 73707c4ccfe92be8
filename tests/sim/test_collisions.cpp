// Collisions: a run that drives into a door post ends `collided` with the contact as an event
// (bodies, peak force), unless the scenario expects it; rolling on the floor and up a ramp
// is no collision.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::run {
namespace {

namespace fs = std::filesystem;

scenario::Scenario door_post(bool expected) {
  const std::string text =
      "name: door-post\nduration_s: 5\n"
      "initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
      "reference: {type: constant, v_mps: 0.5, w_radps: 0.0}\n"
      "controller: {type: kanayama, state_source: estimated}\n"
      "road:\n  contact: lugre\n  theta: 1.0\n  obstacles:\n"
      "    - {x_m: 2.0, y_m: -0.26, size_x_m: 0.1, size_y_m: 0.1, height_m: 1.0}\n" +
      std::string(expected ? "expect: {collision: true}\n" : "");
  return scenario::parse_scenario(text, "door_post.yaml",
                                  fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
}

TEST(Collisions, DrivingIntoADoorPostEndsCollidedWithTheContactAsEvent) {
  const scenario::Scenario s = door_post(false);
  const RunResult r = run_scenario(s);
  EXPECT_EQ(r.status, RunStatus::kCollided) << r.cause;
  ASSERT_FALSE(r.events.empty());
  const RunEvent& e = r.events.front();
  EXPECT_EQ(e.kind, "collision");
  EXPECT_NE(e.bodies.find("obstacle_0"), std::string::npos) << e.bodies;
  EXPECT_GT(e.peak_force_N, 100.0);  // the chair's weight is about 1.9 kN
  // the post stands 1.7 m ahead of the chair's front at 0.5 m/s: not before 2.5 s
  EXPECT_GT(e.t_s, 2.5);
  EXPECT_NE(r.cause.find("collision"), std::string::npos);
  const nlohmann::json j = summary_json(s, r);
  EXPECT_EQ(j["status"], "collided");
  EXPECT_EQ(j["events"][0]["kind"], "collision");
  EXPECT_TRUE(j["events"][0]["peak_force_N"].is_number());
}

TEST(Collisions, AnExpectedCollisionIsNoFailureAndItsAbsenceIs) {
  const RunResult hit = run_scenario(door_post(true));
  EXPECT_EQ(hit.status, RunStatus::kOk) << hit.cause;
  ASSERT_FALSE(hit.checks.empty());
  EXPECT_EQ(hit.checks.back().name, "collision");
  EXPECT_TRUE(hit.checks.back().pass);
  // the same expectation on a clear floor: no collision, a failed check
  scenario::Scenario clear = door_post(true);
  clear.road.obstacles.clear();
  const RunResult miss = run_scenario(clear);
  EXPECT_EQ(miss.status, RunStatus::kOk);
  EXPECT_TRUE(miss.events.empty());
  ASSERT_FALSE(miss.checks.empty());
  EXPECT_FALSE(miss.checks.back().pass);
}

TEST(Collisions, ClimbingTheShowcaseRampIsNoCollision) {
  const scenario::Scenario s = scenario::load_scenario(
      fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios/showcase/ramp_climb_and_stop.yaml");
  const RunResult r = run_scenario(s);
  EXPECT_EQ(r.status, RunStatus::kOk) << r.cause;
  for (const RunEvent& e : r.events) ADD_FAILURE() << describe(e);
}

}  // namespace
}  // namespace wheeltwin::run
