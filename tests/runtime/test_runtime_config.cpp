#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/testing/error_message.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

using wheeltwin::testing::absolute;

// the message of the input::SetupError that parsing text throws ("" when none)
std::string error_of(const std::string& text) {
  return testing::error_message<input::SetupError>([&] { parse_config(text, "chair.yaml"); });
}

TEST(RuntimeConfig, TheExampleConfigurationLoadsWithItsValues) {
  const RuntimeConfig c = load_config(WHEELTWIN_CONFIG_DIR "/chair.yaml");
  EXPECT_EQ(c.law, "kanayama");
  EXPECT_WITHIN(c.gains.get("k_x", 0.0), 1.5, absolute(0.0));
  EXPECT_WITHIN(c.loop.rate_hz, 200.0, absolute(0.0));
  EXPECT_WITHIN(c.motor.supply_V, 24.0, absolute(0.0));
  EXPECT_WITHIN(c.safety.over_temperature_C, 65.0, absolute(0.0));
  EXPECT_WITHIN(c.sensors.max_wheel_speed_radps, SensorLimits{}.max_wheel_speed_radps,
                absolute(0.0));
  EXPECT_EQ(c.backend, Backend::kSim);
  EXPECT_EQ(c.host_link.bind_host, "127.0.0.1");
  EXPECT_EQ(c.chair_link.peer_port, 47813);
}

TEST(RuntimeConfig, ErrorsNameFileLineColumnKeyValueAndRule) {
  const std::string text =
      "controller:\n"
      "  type: kanayama\n"
      "  gains:\n"
      "    k_x: -3\n";
  EXPECT_EQ(error_of(text), "chair.yaml:4:10: controller.gains.k_x = -3: must be in [0, 100]");
  EXPECT_EQ(error_of("safety:\n  over_temperature_C: 90\n"),
            "chair.yaml:2:23: safety.over_temperature_C = 90: must be in [60, 70]");
  EXPECT_EQ(error_of("sensors:\n  max_tilt_rad: 2\n"),
            "chair.yaml:2:17: sensors.max_tilt_rad = 2: must be in [0.01, 1.49]");
  EXPECT_EQ(error_of("motor:\n  supply_V: high\n"),
            "chair.yaml:2:13: motor.supply_V = high: must be a number");
}

TEST(RuntimeConfig, UnknownKeysAndGainsOfAnotherLawAreErrors) {
  EXPECT_EQ(error_of("loop:\n  rate: 200\n"), "chair.yaml:2:3: loop.rate = rate: unknown key");
  EXPECT_EQ(error_of("gains:\n  k_q: 1\n"),
            "chair.yaml:2:3: gains.k_q: unknown key: not a gain of law 'kanayama' (k_x, k_y, "
            "k_th, servo_kp, servo_ki, feedforward)");
  EXPECT_NE(
      error_of("controller:\n  type: nonsense\n").find("controller.type = nonsense: unknown law"),
      std::string::npos);
}

TEST(RuntimeConfig, InconsistentSafetyLimitsAreRejectedWithTheRule) {
  const std::string e = error_of("safety:\n  speed_limit_mps: 1.5\n");
  EXPECT_NE(e.find("chair.yaml:2:3: safety = {...}: speed limits must be stoppable"),
            std::string::npos)
      << e;
}

TEST(RuntimeConfig, LinkBackendNeedsAKeyFile) {
  const std::string e = error_of("hardware:\n  backend: link\n");
  EXPECT_NE(e.find("chair.yaml:2:12: link.key_file = link: required by the link backend"),
            std::string::npos)
      << e;
  EXPECT_NE(error_of("hardware:\n  backend: can\n").find("must be sim or link"), std::string::npos);
}

TEST(RuntimeConfig, SyntaxErrorsCarryTheirPosition) {
  const std::string e = error_of("loop: {rate_hz: 200\n");
  EXPECT_TRUE(std::regex_search(e, std::regex("^chair\\.yaml:[0-9]+:[0-9]+: "))) << e;
}

// writes text to a scratch file named name and returns its path
std::string scratch_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream f(path, std::ios::trunc);
  f << text;
  return path;
}

TEST(RuntimeConfig, AGainsFileAsTuneWritesItOverridesTheConfiguration) {
  const std::string path = scratch_file(
      "wheeltwin_best_gains.yaml", "# tuned\nlaw: kanayama\ngains:\n  k_x: 2.5\n  servo_kp: 80\n");
  RuntimeConfig c = parse_config("", "defaults");
  apply_gains_file(path, &c);
  EXPECT_WITHIN(c.gains.get("k_x", 0.0), 2.5, absolute(0.0));
  EXPECT_WITHIN(c.gains.get("servo_kp", 0.0), 80.0, absolute(0.0));
  EXPECT_EQ(c.gains_source, path + " (--gains)");
  scratch_file("wheeltwin_best_gains.yaml", "law: kanayama\ngains:\n  k_x: 500\n");
  try {
    apply_gains_file(path, &c);
    ADD_FAILURE() << "out-of-range gain accepted";
  } catch (const input::SetupError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3:8: gains.k_x = 500: must be in [0, 100]");
  }
  std::remove(path.c_str());
}

TEST(RuntimeConfig, AGainsFileOfAnotherLawIsRefusedAtItsLawLine) {
  const std::string path =
      scratch_file("wheeltwin_slip_gains.yaml", "law: backstepping_slip\ngains:\n  k_x: 2.5\n");
  RuntimeConfig c = parse_config("", "defaults");
  try {
    apply_gains_file(path, &c);
    ADD_FAILURE() << "gains of backstepping_slip loaded into kanayama";
  } catch (const input::SetupError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":1:6: law = backstepping_slip: ", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("kanayama"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(RuntimeConfig, AGainsFileWithoutItsLawIsRefused) {
  // the flat file `wheeltwin tune` used to write: the law it belongs to is unknown
  const std::string path = scratch_file("wheeltwin_flat_gains.yaml", "k_x: 2.5\n");
  RuntimeConfig c = parse_config("", "defaults");
  try {
    apply_gains_file(path, &c);
    ADD_FAILURE() << "a gains file without law: accepted";
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1:1: k_x: unknown key"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("law: is required"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(RuntimeConfig, ControllerGainsMayNameAGainsFileBesideTheConfiguration) {
  scratch_file("wheeltwin_tuned.yaml", "law: kanayama\ngains: {k_y: 4.5}\n");
  const std::string config = scratch_file(
      "wheeltwin_chair.yaml", "controller:\n  type: kanayama\n  gains: wheeltwin_tuned.yaml\n");
  const RuntimeConfig c = load_config(config);
  EXPECT_WITHIN(c.gains.get("k_y", 0.0), 4.5, absolute(0.0));
  EXPECT_NE(c.gains_source.find("wheeltwin_tuned.yaml"), std::string::npos) << c.gains_source;
  EXPECT_FALSE(c.backend_explicit);
  scratch_file("wheeltwin_tuned.yaml", "law: sliding_mode\ngains: {}\n");
  try {
    load_config(config);
    ADD_FAILURE() << "gains of another law accepted in controller.gains";
  } catch (const input::SetupError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(config + ":3:10: controller.gains = wheeltwin_tuned.yaml: ", 0), 0u)
        << what;
    EXPECT_NE(what.find("wheeltwin_tuned.yaml:1:6: law = sliding_mode"), std::string::npos) << what;
  }
}

TEST(RuntimeConfig, ARelativeKeyFileIsTakenFromTheConfigurationsFolderNotTheCurrentOne) {
  // the noticed bug: link.key_file was opened relative to wherever the runtime started
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "wheeltwin_key_file_folder";
  std::filesystem::create_directories(dir);
  const std::filesystem::path config = dir / "chair.yaml";
  std::ofstream(config) << "link:\n  key_file: keys/link.key\n";
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path());
  const RuntimeConfig c = load_config(config.string());
  std::filesystem::current_path(cwd);
  EXPECT_EQ(std::filesystem::path(c.key_file), dir / "keys/link.key");
  // an absolute path stays as it is
  std::ofstream(config) << "link:\n  key_file: /etc/wheeltwin/link.key\n";
  EXPECT_EQ(load_config(config.string()).key_file, "/etc/wheeltwin/link.key");
}

TEST(RuntimeConfig, TheConfigurationRecordsWhetherItChoseTheBackend) {
  EXPECT_FALSE(parse_config("", "defaults").backend_explicit);
  EXPECT_TRUE(parse_config("hardware:\n  backend: sim\n", "c.yaml").backend_explicit);
  EXPECT_EQ(parse_config("", "built-in defaults").source, "built-in defaults");
}

TEST(RuntimeConfig, EstimatorDefaultsToTheEkfForSlipLawsAndTheLoadGeometryIsConfigurable) {
  EXPECT_EQ(parse_config("", "defaults").loop.estimator, control::EstimatorKind::kChain);
  EXPECT_EQ(parse_config("controller: {type: backstepping_slip}\n", "c.yaml").loop.estimator,
            control::EstimatorKind::kEkf);
  EXPECT_EQ(parse_config("controller: {type: backstepping_slip, estimator: chain}\n", "c.yaml")
                .loop.estimator,
            control::EstimatorKind::kChain);
  EXPECT_EQ(parse_config("controller: {type: kanayama, estimator: ekf}\n", "c.yaml").loop.estimator,
            control::EstimatorKind::kEkf);
  const RuntimeConfig c = parse_config("platform: {h_cg_m: 0.5, wheelbase_m: 0.6}\n", "c.yaml");
  EXPECT_WITHIN(c.loop.platform.h_cg_m, 0.5, absolute(0.0));
  EXPECT_WITHIN(c.loop.platform.wheelbase_m, 0.6, absolute(0.0));
  EXPECT_WITHIN(parse_config("", "d").loop.platform.h_cg_m, 0.44, absolute(0.0));
  EXPECT_EQ(error_of("controller: {type: kanayama, estimator: ukf}\n"),
            "chair.yaml:1:41: controller.estimator = ukf: must be one of chain, ekf");
}

}  // namespace
}  // namespace wheeltwin::runtime
