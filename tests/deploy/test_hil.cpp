// HIL: the twin as the chair's sub-controller and host, over the link on loopback, to a
// separate wheeltwin-controller process; and the ways starting that process can fail.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "deploy_fixture.hpp"
#include "wheeltwin/deploy/hil_runtime.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::deploy {
namespace {

namespace fs = std::filesystem;
using testing::max_difference;
using testing::max_from;
using testing::straight_scenario;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// launches binary as the HIL controller with the default configuration for a 1 s run
auto launch_controller(const fs::path& binary, std::string* error, double connect_timeout_s = -1) {
  HilOptions o;
  o.controller_binary = binary;
  if (connect_timeout_s > 0.0) o.connect_timeout_s = connect_timeout_s;
  return HilRuntime::launch(runtime::parse_config("", "(defaults)"), 1.0, o, error);
}

// the same scenario in SIL and in HIL: the position error may differ by what one control
// period of latency explains, the reference's top speed times the period (0.5 m/s x 5 ms)
TEST(Hil, TracksLikeSilWithinWhatOnePeriodOfLatencyExplains) {
  const scenario::Scenario sil = straight_scenario("sil", 3.0);
  const scenario::Scenario hil = straight_scenario("hil", 3.0);
  const run::RunResult a = run::run_scenario(sil);
  // HIL results hold only while the rig keeps real time (a loaded machine can stall both
  // processes for longer than two periods, and the runtime then stops for a missing sample):
  // up to three tries for one that did
  run::RunResult b;
  for (int attempt = 0; attempt < 3; ++attempt) {
    b = run::run_scenario(hil);
    std::printf("  attempt %d: %s\n", attempt + 1, b.deploy_report.c_str());
    if (b.status != run::RunStatus::kOk || b.hil.realtime) break;
  }
  ASSERT_TRUE(b.hil.realtime) << "the machine did not keep real time in three HIL runs";
  ASSERT_EQ(a.status, run::RunStatus::kOk) << a.cause;
  ASSERT_EQ(b.status, run::RunStatus::kOk) << b.cause;
  ASSERT_EQ(a.recorder.rows().size(), b.recorder.rows().size());

  const double v_max = max_from(a, 0.0, [](const run::Row& r) { return r.ref.eta.x(); });
  const double bound_m = v_max / sil.controller.rate_hz;
  const double diff_m = max_difference(a, b, [](const run::Row& r) { return r.pos_err_m; });
  const double pose_diff_m = max_difference(a, b, [](const run::Row& r) { return r.pose_P.x(); });
  std::printf(
      "SIL vs HIL: max |position error difference| %.3g m, max |x difference| %.3g m, bound "
      "(one period at %.2f m/s) %.3g m; HIL wall %.2f s for %.1f s\n",
      diff_m, pose_diff_m, v_max, bound_m, b.wall_time_s, b.t_end_s);
  EXPECT_LE(diff_m, bound_m);
  EXPECT_LE(pose_diff_m, bound_m);
  // real time: the controller's clock paces the twin
  EXPECT_GT(b.wall_time_s, 0.9 * hil.duration_s);
}

TEST(Hil, MissingControllerBinaryIsAClearErrorWithoutWaiting) {
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  const auto h = launch_controller("/nonexistent/wheeltwin-controller", &error);
  EXPECT_FALSE(h);
  EXPECT_NE(error.find("wheeltwin-controller not found"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/wheeltwin-controller"), std::string::npos) << error;
  EXPECT_LT(seconds_since(t0), 1.0);
}

TEST(Hil, RunWithAMissingControllerEndsWithStatusErrorNamingIt) {
  ::setenv("WHEELTWIN_CONTROLLER", "/nonexistent/wheeltwin-controller", 1);
  const auto t0 = std::chrono::steady_clock::now();
  const run::RunResult r = run::run_scenario(straight_scenario("hil", 1.0));
  ::unsetenv("WHEELTWIN_CONTROLLER");
  EXPECT_EQ(r.status, run::RunStatus::kError);
  EXPECT_NE(r.cause.find("HIL: wheeltwin-controller not found"), std::string::npos) << r.cause;
  EXPECT_NE(r.cause.find("$WHEELTWIN_CONTROLLER=/nonexistent/wheeltwin-controller"),
            std::string::npos)
      << r.cause;
  EXPECT_LT(seconds_since(t0), 5.0);
}

TEST(Hil, ControllerThatExitsAtStartUpIsReportedWithItsExitStatus) {
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  const auto h = launch_controller("/bin/false", &error);
  ASSERT_TRUE(h) << error;
  EXPECT_FALSE(h->start(runtime::SensorSample{}, &error));
  EXPECT_NE(error.find("exited with status 1 during start-up"), std::string::npos) << error;
  EXPECT_LT(seconds_since(t0), 2.0);
}

TEST(Hil, ControllerThatNeverConnectsTimesOutAndIsStopped) {
  // a stand-in that ignores its arguments and never speaks
  const fs::path script =
      fs::temp_directory_path() / ("wheeltwin_silent_" + std::to_string(::getpid()) + ".sh");
  {
    std::ofstream f(script);
    f << "#!/bin/sh\nexec sleep 30\n";
  }
  ::chmod(script.c_str(), 0700);
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  {
    const auto h = launch_controller(script, &error, 0.5);
    ASSERT_TRUE(h) << error;
    EXPECT_FALSE(h->start(runtime::SensorSample{}, &error));
  }
  EXPECT_NE(error.find("did not reach automatic running within 0.5 s"), std::string::npos) << error;
  EXPECT_LT(seconds_since(t0), 4.0);
  fs::remove(script);
}

TEST(Hil, ConfigTakenAsItIsMustBeALinkBackendWithAKeyFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("wheeltwin_as_is_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto attempt = [&dir](const std::string& yaml) {
    std::ofstream(dir / "chair.yaml") << yaml;
    HilOptions o;
    o.controller_config = dir / "chair.yaml";
    std::string error;
    const auto h = HilRuntime::launch(runtime::parse_config("", "(defaults)"), 1.0, o, &error);
    EXPECT_FALSE(h);
    return error;
  };
  const std::string sim = attempt("hardware: {backend: sim}\n");
  EXPECT_NE(sim.find("chair.yaml: hardware.backend is sim"), std::string::npos) << sim;
  const std::string bad = attempt("hardware: {backend: lnk}\n");
  EXPECT_NE(bad.find("chair.yaml:1:21: hardware.backend = lnk: must be sim or link"),
            std::string::npos)
      << bad;
  const std::string no_key = attempt(
      "hardware: {backend: link}\nlink: {key_file: " + (dir / "absent.key").string() + "}\n");
  EXPECT_NE(no_key.find("absent.key: cannot open key file"), std::string::npos) << no_key;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheeltwin::deploy
