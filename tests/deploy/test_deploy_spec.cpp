// The scenario key deploy: {mode, config}: values, paths relative to the scenario file, and
// located errors.
#include <gtest/gtest.h>

#include "deploy_fixture.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::deploy {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& deploy_block, const std::string& controller = "") {
  const std::string text =
      "name: d\nduration_s: 1\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: "
      "0}\nreference: {type: constant, v_mps: 0.1, w_radps: 0}\n" +
      controller + deploy_block;
  try {
    scenario::parse_scenario(text, "d.yaml", fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(DeploySpec, ModeAndConfigPathRelativeToTheScenario) {
  const scenario::Scenario s = testing::straight_scenario("hil", 1.0, "");
  EXPECT_EQ(s.deploy.mode, scenario::DeployMode::kHil);
  EXPECT_TRUE(s.deploy.config.empty());
  const std::string text =
      "name: d\nduration_s: 1\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: "
      "0}\nreference: {type: constant, v_mps: 0.1, w_radps: 0}\n"
      "deploy: {mode: sil, config: ../chair/config/chair.yaml}\n";
  const scenario::Scenario t =
      scenario::parse_scenario(text, "d.yaml", fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
  EXPECT_EQ(fs::weakly_canonical(t.deploy.config),
            fs::weakly_canonical(fs::path(WHEELTWIN_SOURCE_DIR) / "chair/config/chair.yaml"));
  // absent: the library alone
  EXPECT_EQ(error_of(""), "");
}

TEST(DeploySpec, BadValuesAreLocatedErrors) {
  const std::string bad_mode = error_of("deploy: {mode: fast}\n");
  EXPECT_NE(bad_mode.find("d.yaml:5:"), std::string::npos) << bad_mode;
  EXPECT_NE(bad_mode.find("deploy.mode"), std::string::npos) << bad_mode;
  EXPECT_NE(bad_mode.find("fast"), std::string::npos) << bad_mode;
  const std::string missing = error_of("deploy: {mode: sil, config: nowhere.yaml}\n");
  EXPECT_NE(missing.find("deploy.config"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
  const std::string unknown = error_of("deploy: {mode: sil, rate: 3}\n");
  EXPECT_NE(unknown.find("deploy.rate"), std::string::npos) << unknown;
  const std::string oracle =
      error_of("deploy: {mode: hil}\n", "controller: {type: kanayama, state_source: oracle}\n");
  EXPECT_NE(oracle.find("d.yaml:5:"), std::string::npos) << oracle;
  EXPECT_NE(oracle.find("controller.state_source"), std::string::npos) << oracle;
  EXPECT_NE(oracle.find("cannot be deployed"), std::string::npos) << oracle;
}

TEST(DeploySpec, TheScenariosControllerReplacesTheConfigurationsOne) {
  scenario::Scenario s = testing::straight_scenario("sil", 1.0);
  s.controller.type = "backstepping";
  s.controller.rate_hz = 100.0;
  s.controller.torque_limit_Nm = 40.0;
  const runtime::RuntimeConfig c = deployed_config(s);
  EXPECT_EQ(c.law, "backstepping");
  EXPECT_EQ(c.gains.size(),
            0u);  // chair/config/chair.yaml's kanayama gains are not carried over
  EXPECT_DOUBLE_EQ(c.loop.rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(c.loop.torque_limit_Nm, 40.0);
  // the rest is the configuration file's
  EXPECT_DOUBLE_EQ(c.safety.obstacle_stop_m, 0.5);
  EXPECT_DOUBLE_EQ(c.loop.platform.m_kg, 196.6);
}

TEST(DeploySpec, ConfigAsIsRunsTheFileUnchangedAndNeedsHilAndAFile) {
  scenario::Scenario s = testing::straight_scenario("hil", 1.0);
  s.controller.type = "backstepping";
  s.deploy.config = fs::path(WHEELTWIN_SOURCE_DIR) / "chair/config/chair.yaml";
  s.deploy.config_as_is = true;
  const runtime::RuntimeConfig c = deployed_config(s);
  EXPECT_EQ(c.law, "kanayama");  // the file's controller, not the scenario's
  EXPECT_EQ(c.gains.size(), 6u);
  s.controller.rate_hz = 100.0;
  try {
    deployed_config(s);
    ADD_FAILURE() << "a rate other than the file's was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("loop.rate_hz 200"), std::string::npos) << e.what();
  }

  const std::string sil = error_of(
      "deploy: {mode: sil, config: ../chair/config/chair.yaml, "
      "config_as_is: true}\n");
  EXPECT_NE(sil.find("d.yaml:5:"), std::string::npos) << sil;
  EXPECT_NE(sil.find("deploy.config_as_is"), std::string::npos) << sil;
  EXPECT_NE(sil.find("needs deploy.mode hil and deploy.config"), std::string::npos) << sil;
  EXPECT_NE(error_of("deploy: {mode: hil, config_as_is: true}\n").find("deploy.config_as_is"),
            std::string::npos);
  EXPECT_EQ(
      error_of("deploy: {mode: hil, config: ../chair/config/chair.yaml, config_as_is: true}\n"),
      "");
}

}  // namespace
}  // namespace wheeltwin::deploy
