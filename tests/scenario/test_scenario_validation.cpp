// Scenario validation: every malformed file is rejected before anything runs, with the file,
// line, column, key path, value and the rule it breaks.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "malformed_case.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace {

namespace fs = std::filesystem;
namespace input = wheeltwin::input;
namespace scenario = wheeltwin::scenario;

// a valid scenario; each case below replaces one line of it
const std::string kValid =
    "name: ok\n"                                               // 1
    "duration_s: 5\n"                                          // 2
    "initial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"         // 3
    "reference: {type: constant, v_mps: 0.5, w_radps: 0.1}\n"  // 4
    "controller:\n"                                            // 5
    "  type: kanayama\n"                                       // 6
    "  rate_hz: 200\n"                                         // 7
    "  gains: {k_x: 1.0}\n"                                    // 8
    "road: {friction: 1.0}\n"                                  // 9
    "physics: {timestep_s: 0.001}\n";                          // 10

std::string with_line(int line, const std::string& text) {
  std::string out;
  int n = 1;
  std::size_t start = 0;
  while (start < kValid.size()) {
    const std::size_t end = kValid.find('\n', start);
    out += (n == line) ? text : kValid.substr(start, end - start);
    out += '\n';
    start = end + 1;
    ++n;
  }
  return out;
}

// text with its first `from` replaced by `to`
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

using Case = wheeltwin::testing::MalformedCase;

class MalformedScenario : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedScenario, IsRejectedWithLineKeyAndRule) {
  wheeltwin::testing::expect_rejected(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Rules, MalformedScenario,
    ::testing::Values(
        Case{"negative duration", with_line(2, "duration_s: -5"), 2, "duration_s", "must be in"},
        Case{"duration not a number", with_line(2, "duration_s: long"), 2, "duration_s",
             "must be a finite number"},
        Case{"unknown top-level key", with_line(9, "raod: {friction: 1.0}"), 9, "raod",
             "unknown key"},
        Case{"unknown controller", with_line(6, "  type: pid_magic"), 6, "controller.type",
             "must be one of"},
        Case{"gain out of range", with_line(8, "  gains: {k_x: -1}"), 8, "controller.gains.k_x",
             "must be in"},
        Case{"gain the law does not have", with_line(8, "  gains: {k_q: 1}"), 8,
             "controller.gains.k_q", "unknown key"},
        Case{"heading given twice",
             with_line(3, "initial_pose: {x_m: 0, y_m: 0, heading_deg: 0, heading_rad: 0}"), 3,
             "initial_pose.heading_rad", "not both"},
        Case{"heading missing", with_line(3, "initial_pose: {x_m: 0, y_m: 0}"), 3,
             "initial_pose.heading_deg", "is required"},
        Case{"unknown reference type", with_line(4, "reference: {type: spiral}"), 4,
             "reference.type", "must be one of"},
        Case{"infinite speed", with_line(4, "reference: {type: constant, v_mps: .inf}"), 4,
             "reference.v_mps", "finite"},
        Case{"traction friction share above 1", with_line(8, "  traction: {friction_use: 1.5}"), 8,
             "controller.traction.friction_use", "must be in (0, 1]"},
        Case{"traction slip onset zero", with_line(8, "  traction: {slip_onset_mps: 0}"), 8,
             "controller.traction.slip_onset_mps", "must be in (0, 5]"},
        Case{"traction load margin too large", with_line(8, "  traction: {load_margin: 0.95}"), 8,
             "controller.traction.load_margin", "must be in [0, 0.9]"},
        Case{"traction switch not a boolean", with_line(8, "  traction: {enabled: maybe}"), 8,
             "controller.traction.enabled", "true or false"},
        Case{"traction key unknown", with_line(8, "  traction: {tcs_gain: 3}"), 8,
             "controller.traction.tcs_gain", "unknown key"},
        Case{"control period not a whole number of steps", with_line(7, "  rate_hz: 300"), 7,
             "controller.rate_hz", "whole number of physics steps"},
        Case{"timestep too large", with_line(10, "physics: {timestep_s: 0.5}"), 10,
             "physics.timestep_s", "must be in"},
        Case{"integrator RK4 (unusable with step1/step2)",
             with_line(10, "physics: {integrator: RK4}"), 10, "physics.integrator",
             "must be one of"},
        Case{"friction negative", with_line(9, "road: {friction: -0.3}"), 9, "road.friction",
             "must be in"},
        Case{"controller not a mapping",
             kValid.substr(0, kValid.find("controller:")) + "controller: kanayama\n", 5,
             "controller", "must be a mapping"},
        Case{"YAML syntax error", with_line(4, "reference: {type: constant, v_mps: 0.5"), 5,
             "<document>", "YAML syntax error"},
        Case{"missing name", with_line(1, "# no name"), 2, "name", "is required"},
        Case{"coincident waypoints",
             with_line(4,
                       "reference: {type: path, waypoints: [{x_m: 0, y_m: 0, heading_deg: 0}, "
                       "{x_m: 1, y_m: 0, heading_deg: 0}, {x_m: 1, y_m: 0, heading_deg: 0}]}"),
             4, "reference.waypoints[1]", "segment 1"},
        Case{"heading the path cannot take",
             with_line(4,
                       "reference: {type: path, waypoints: [{x_m: 0, y_m: 0, heading_deg: 0}, "
                       "{x_m: 1, y_m: 0, heading_deg: 180}]}"),
             4, "reference.waypoints[0]", "segment 0"},
        Case{"negative gyro bias spread",
             with_line(9, "sensors: {model: chair, gyro: {bias_sigma_radps: -0.01}}"), 9,
             "sensors.gyro.bias_sigma_radps", "must be in"},
        Case{"unknown sensor model", with_line(9, "sensors: {model: perfect}"), 9, "sensors.model",
             "must be one of"},
        Case{"unknown sensor parameter", with_line(9, "sensors: {encoder: {cpr: 2000}}"), 9,
             "sensors.encoder.cpr", "unknown key"},
        Case{"encoder pulses not whole", with_line(9, "sensors: {encoder: {ppr: 500.5}}"), 9,
             "sensors.encoder.ppr", "whole number"},
        Case{"quadrature of three edges", with_line(9, "sensors: {encoder: {quadrature: 3}}"), 9,
             "sensors.encoder.quadrature", "one of 1, 2, 4"},
        Case{"AHRS faster than the physics",
             replaced(with_line(10, "physics: {timestep_s: 0.002}"), "road: {friction: 1.0}",
                      "sensors: {ahrs: {sample_rate_hz: 1000}}"),
             9, "sensors.ahrs.sample_rate_hz", "physics rate"},
        Case{"AHRS latency beyond its history", with_line(9, "sensors: {ahrs: {latency_s: 0.5}}"),
             9, "sensors.ahrs.latency_s", "must be in"},
        Case{"ranger minimum above its maximum",
             with_line(9, "sensors: {ultrasound: {min_range_m: 3, max_range_m: 2}}"), 9,
             "sensors.ultrasound.min_range_m", "must be below"},
        Case{"turn of zero angle in a sequence",
             with_line(4,
                       "reference: {type: sequence, steps: [{straight: {distance_m: 1}}, "
                       "{turn: {angle_deg: 0}}]}"),
             4, "reference.steps[1]", "segment 1"}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string n = p.param.what;
      for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

TEST(ScenarioLoader, ValidScenarioLoadsWithDefaultsFilled) {
  const scenario::Scenario s = scenario::parse_scenario(kValid, "ok.yaml", fs::current_path());
  EXPECT_EQ(s.name, "ok");
  EXPECT_EQ(s.controller.type, "kanayama");
  EXPECT_DOUBLE_EQ(s.controller.gains.at("k_x"), 1.0);
  EXPECT_DOUBLE_EQ(s.log.rate_hz, 100.0);
  EXPECT_EQ(s.source_sha256.size(), 64u);
}

TEST(ScenarioLoader, AllIssuesOfAFileAreReportedTogether) {
  std::string text = with_line(2, "duration_s: -1");
  text = text.substr(0, text.find("road:")) + "road: {friction: -1}\n";
  try {
    scenario::parse_scenario(text, "two.yaml", fs::current_path());
    FAIL();
  } catch (const input::SetupError& e) {
    EXPECT_EQ(e.issues().size(), 2u) << e.what();
  }
}

TEST(ScenarioLoader, EveryBundledScenarioIsValid) {
  int n = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(WHEELTWIN_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    // tuning files, sweeps and Monte Carlo files are checked by the tune and batch tests
    // (RunPlan.EveryBundledBatchFileExpands)
    const std::string p = entry.path().string();
    if (p.find("/tuning/") != std::string::npos) continue;
    const YAML::Node doc = YAML::LoadFile(p);
    if (doc["sweep"] || doc["monte_carlo"]) continue;
    EXPECT_NO_THROW(scenario::load_scenario(entry.path())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

// a scratch folder holding a gains file called tuned.yaml with text
fs::path folder_with_gains_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "tuned.yaml") << text;
  return dir;
}

TEST(ScenarioLoader, ControllerGainsMayNameAGainsFileRelativeToTheScenario) {
  const fs::path dir = folder_with_gains_file("wheeltwin_gains_same_law",
                                              "# from tune\nlaw: kanayama\ngains:\n  k_x: 2.25\n");
  const scenario::Scenario s =
      scenario::parse_scenario(with_line(8, "  gains: out/tuned.yaml"), "g.yaml", dir);
  ASSERT_EQ(s.controller.gains.size(), 1u);
  EXPECT_DOUBLE_EQ(s.controller.gains.at("k_x"), 2.25);
  EXPECT_EQ(s.controller.gains_file, (dir / "out" / "tuned.yaml").string());
}

TEST(ScenarioLoader, AGainsFileOfAnotherLawIsAnErrorAtItsLawLine) {
  const fs::path dir = folder_with_gains_file("wheeltwin_gains_other_law",
                                              "law: backstepping_slip\ngains:\n  k_x: 2.25\n");
  try {
    scenario::parse_scenario(with_line(8, "  gains: out/tuned.yaml"), "g.yaml", dir);
    FAIL() << "gains of backstepping_slip loaded into kanayama";
  } catch (const input::SetupError& e) {
    const std::string what = e.what();
    // located at the scenario's key and at the gains file's law
    EXPECT_EQ(what.rfind("g.yaml:8:10: controller.gains = out/tuned.yaml: ", 0), 0u) << what;
    EXPECT_NE(what.find("tuned.yaml:1:6: law = backstepping_slip: these gains belong to law "
                        "backstepping_slip"),
              std::string::npos)
        << what;
  }
}

TEST(ScenarioLoader, AGainsFileOutOfRangeIsReportedAtItsOwnLine) {
  const fs::path dir =
      folder_with_gains_file("wheeltwin_gains_range", "law: kanayama\ngains:\n  k_x: -4\n");
  try {
    scenario::parse_scenario(with_line(8, "  gains: out/tuned.yaml"), "g.yaml", dir);
    FAIL() << "gain out of range accepted";
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("tuned.yaml:3:8: gains.k_x = -4: must be in [0, 100]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace

TEST(ScenarioLoader, EstimatorDefaultsToTheEkfForSlipLawsOnTheirSensorsAndToTheChainOtherwise) {
  const auto estimator = [](const std::string& controller) {
    const std::string text =
        replaced(replaced(kValid, "  type: kanayama\n", controller), "  gains: {k_x: 1.0}\n", "");
    return scenario::parse_scenario(text, "e.yaml", fs::current_path()).controller.estimator;
  };
  using wheeltwin::control::EstimatorKind;
  EXPECT_EQ(estimator("  type: backstepping_slip\n  state_source: estimated\n"),
            EstimatorKind::kEkf);
  EXPECT_EQ(estimator("  type: sliding_mode_robust\n  state_source: estimated\n"),
            EstimatorKind::kEkf);
  EXPECT_EQ(estimator("  type: backstepping_slip\n  state_source: oracle\n"),
            EstimatorKind::kChain);
  EXPECT_EQ(estimator("  type: kanayama\n  state_source: estimated\n"), EstimatorKind::kChain);
  EXPECT_EQ(estimator("  type: backstepping_slip\n  state_source: estimated\n  estimator: chain\n"),
            EstimatorKind::kChain);
}
