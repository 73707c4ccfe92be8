// The `faults:` list of scenario files: defaults filled in, every violation located
// (file:line:column, key path, value, rule) and naming what is allowed.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/scenario/fault_loader.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::scenario {
namespace {

// reads `faults` of text as the scenario loader does, with deploy mode sil
std::vector<FaultSpec> read(const std::string& text, const std::string& mode = "sil") {
  IssueLog log("f.yaml");
  const YAML::Node root = YAML::Load(text);
  MapReader r(root, "", log);
  DeploySpec deploy;
  deploy.mode = *input::parse<DeployMode>(mode);
  auto out = read_faults(r, deploy, 10.0);
  log.throw_if_any();
  return out;
}

// the issues of text, one a line
std::string issues(const std::string& text, const std::string& mode = "sil") {
  try {
    read(text, mode);
  } catch (const input::SetupError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultLoader, EntriesGetTheirKindsDefaults) {
  const auto f = read(R"(faults:
  - {target: encoder, channel: left, kind: delayed, start_s: 2}
  - {target: command, kind: off, start_s: 1.5, duration_s: 3}
  - {target: motor, kind: fan_blocked}
)");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].channel, "left");
  EXPECT_EQ(f[0].params.at("delay_s"), 0.1);
  EXPECT_EQ(f[0].start_s, 2.0);
  EXPECT_TRUE(std::isinf(f[0].duration_s));
  EXPECT_EQ(f[1].duration_s, 3.0);
  EXPECT_EQ(f[1].channel, "all");
  EXPECT_EQ(f[2].params.at("gain_scale"), 10.0);
  EXPECT_EQ(earliest_fault_onset_s(f), 0.0);
  EXPECT_TRUE(std::isnan(earliest_fault_onset_s({})));
}

TEST(FaultLoader, UnknownTargetKindAndChannelListTheAllowedOnes) {
  const std::string e = issues(R"(faults:
  - {target: lidar, kind: off}
  - {target: encoder, kind: frozen}
  - {target: ahrs, channel: magnetometer, kind: off}
)");
  EXPECT_NE(e.find("f.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("faults[0].target = lidar: must be one of: encoder, ahrs, range"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("f.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("faults[1].kind = frozen: must be one of: off, stuck, garbage, wrong, slow, "
                   "delayed, intermittent"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("faults[2].channel = magnetometer: must be one of: all, attitude, gyro, accel"),
            std::string::npos)
      << e;
}

TEST(FaultLoader, TimesAndParametersOutOfRangeAreLocated) {
  const std::string e = issues(R"(faults:
  - target: encoder
    kind: delayed
    start_s: -1
    delay_s: 5
  - {target: command, kind: off, start_s: 12, duration_s: 0}
  - {target: encoder, kind: slow, rate_hz: 0}
)");
  EXPECT_NE(e.find("f.yaml:4:14: faults[0].start_s = -1: must be >= 0"), std::string::npos) << e;
  EXPECT_NE(e.find("f.yaml:5:14: faults[0].delay_s = 5: must be in (0, 2]"), std::string::npos)
      << e;
  EXPECT_NE(e.find("faults[1].start_s = 12: must be before the end of the run (duration_s = 10)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("faults[1].duration_s = 0: must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("faults[2].rate_hz = 0: must be in (0, 1000]"), std::string::npos) << e;
}

TEST(FaultLoader, AParameterOfAnotherKindNamesTheKindsOwn) {
  const std::string e = issues(R"(faults:
  - {target: encoder, kind: stuck, delay_s: 0.1}
  - {target: ahrs, kind: wrong, scale: 1}
  - {target: range, kind: garbage, min: 1}
)");
  EXPECT_NE(e.find("f.yaml:2:36: faults[0].delay_s: unknown key: encoder fault kind stuck takes no "
                   "parameters"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("faults[1].scale: give scale != 1 or offset != 0"), std::string::npos) << e;
  EXPECT_NE(e.find("faults[2].max: give both min and max, or neither"), std::string::npos) << e;
}

TEST(FaultLoader, FaultsNeedTheRuntimeInTheLoop) {
  const std::string e = issues("faults:\n  - {target: estop, kind: pressed, start_s: 1}\n", "none");
  EXPECT_NE(e.find("f.yaml:2:3: faults = <sequence>: faults act between the twin and the chair "
                   "runtime: they need deploy.mode sil or hil (deploy.mode is none)"),
            std::string::npos)
      << e;
  EXPECT_EQ(issues("faults: []\n", "none"), "");
}

TEST(FaultLoader, TheScenarioLoaderReadsFaults) {
  const std::string text = R"(name: f
duration_s: 2
initial_pose: {x_m: 0, y_m: 0, heading_deg: 0}
reference: {type: constant, v_mps: 0.5, w_radps: 0}
faults:
  - {target: command, kind: off, start_s: 1}
)";
  try {
    parse_scenario(text, "s.yaml", ".");
    FAIL() << "a fault without deploy mode sil or hil was accepted";
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:6:3: faults = <sequence>: faults act between"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wheeltwin::scenario
