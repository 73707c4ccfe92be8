// The local reset of a running wheeltwin-controller through its documented non-interactive
// input (local_reset.fifo, docs/deploy.md step 6): the test plays the sub-controller and the
// host over the link, latches an over-temperature shutdown with hot motor readings, cools
// the motors, and writes 'reset' into the FIFO; the controller's telemetry shows the latch
// held until then and cleared after.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "wheeltwin/common/child_process.hpp"
#include "wheeltwin/common/temp_file.hpp"
#include "wheeltwin/deploy/hil_runtime.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"
#include "wheeltwin/runtime/payloads.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::deploy {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// a loopback endpoint on a kernel-chosen port, sending to peer
std::unique_ptr<runtime::LinkEndpoint> open_endpoint(std::uint16_t peer,
                                                     const runtime::LinkKey& key) {
  runtime::EndpointConfig c;
  c.peer_port = peer;
  std::string error;
  auto e = runtime::LinkEndpoint::open(c, key, &error);
  EXPECT_TRUE(e) << error;
  return e;
}

// a loopback UDP port that was free a moment ago
std::uint16_t free_port(const runtime::LinkKey& key) {
  return open_endpoint(1, key)->bound_port();
}

// the test as the chair's sub-controller and host of a controller process
struct ControllerOnTheLink {
  explicit ControllerOnTheLink(const fs::path& d) : dir(d) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<unsigned char>(3 * i + 1);
  }
  ~ControllerOnTheLink() {
    if (child) child->stop(2.0);
    fs::remove_all(dir);
  }

  // writes the key (0600) and a link-backend configuration with the FIFO reset; starts it
  bool start(std::string* error) {
    const std::uint16_t ctl_chair = free_port(key), ctl_host = free_port(key);
    sub = open_endpoint(ctl_chair, key);
    host = open_endpoint(ctl_host, key);
    const fs::path key_file = dir / "link.key";
    {
      std::ofstream f(key_file);
      for (unsigned char b : key) {
        char hex[3];
        std::snprintf(hex, sizeof hex, "%02x", b);
        f << hex;
      }
    }
    ::chmod(key_file.c_str(), 0600);
    std::ofstream(dir / "chair.yaml")
        << "hardware: {backend: link}\n"
        << "local_reset: {console: false, fifo: " << fifo().string() << "}\n"
        << "link:\n  key_file: " << key_file.string() << "\n"
        << "  host: {bind_port: " << ctl_host << ", peer_port: " << host->bound_port() << "}\n"
        << "  chair: {bind_port: " << ctl_chair << ", peer_port: " << sub->bound_port() << "}\n";
    std::string searched;
    const fs::path binary = find_controller_binary("", &searched);
    if (binary.empty()) {
      *error = "wheeltwin-controller not found: " + searched;
      return false;
    }
    child = common::ChildProcess::spawn(
        binary, {"--config", (dir / "chair.yaml").string(), "--duration", "20"},
        {dir / "controller.log", false, true, {}}, *error);
    return child != nullptr;
  }

  // sends a sample at rest with the given motor temperatures every 5 ms for up to
  // timeout_s, reading telemetry, until until(faults) holds; false on timeout
  template <typename Until>
  bool drive(double motor_temp_C, double timeout_s, Until until) {
    runtime::SensorPayload s;
    s.accel_mps2 = {0.0, 0.0, 9.81};
    s.motor_temp_C = {motor_temp_C, motor_temp_C};
    s.automatic = true;
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < timeout_s) {
      sub->send(s);
      runtime::Frame f;
      runtime::OpenResult r{};
      while (sub->receive(&f, &r)) {
      }
      while (host->receive(&f, &r)) {
        runtime::TelemetryPayload t;
        if (r == runtime::OpenResult::kData && runtime::decode_payload(f, &t)) {
          faults = t.faults;
          ++telemetry;
        }
      }
      if (telemetry > 0 && until(faults)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  fs::path fifo() const { return dir / "reset"; }
  std::string log() const { return common::tail_lines(dir / "controller.log", 8); }

  fs::path dir;
  runtime::LinkKey key{};
  std::unique_ptr<runtime::LinkEndpoint> sub, host;
  std::unique_ptr<common::ChildProcess> child;
  std::uint32_t faults = 0;
  unsigned long telemetry = 0;
};

bool over_temperature(std::uint32_t faults) {
  return (faults & runtime::kFaultOverTemperature) != 0;
}

TEST(LocalResetProcess, ResetLineInTheFifoClearsALatchedOverTemperatureOnceCooled) {
  ControllerOnTheLink c(fs::temp_directory_path() /
                        ("wheeltwin_reset_process_" + std::to_string(::getpid())));
  std::string error;
  ASSERT_TRUE(c.start(&error)) << error;

  // hot motors latch the shutdown (the link binds on the way)
  ASSERT_TRUE(c.drive(80.0, 5.0, over_temperature))
      << "no over-temperature in " << c.telemetry << " telemetry frames; " << c.log();
  // cooled below threshold minus hysteresis: still latched without the reset
  EXPECT_FALSE(c.drive(30.0, 0.5, [](std::uint32_t f) { return !over_temperature(f); }))
      << "the latch cleared without the local reset";

  // the documented input: a line 'reset' in the FIFO the controller created
  struct stat st {};
  ASSERT_EQ(::stat(c.fifo().c_str(), &st), 0) << c.log();
  ASSERT_TRUE(S_ISFIFO(st.st_mode));
  std::ofstream(c.fifo()) << "reset\n";
  EXPECT_TRUE(c.drive(30.0, 1.0, [](std::uint32_t f) { return !over_temperature(f); }))
      << "faults 0x" << std::hex << c.faults << " after the reset; " << c.log();
  EXPECT_TRUE(c.child->running()) << c.log();
}

TEST(LocalResetProcess, ResetWhileStillHotKeepsTheShutdownLatched) {
  ControllerOnTheLink c(fs::temp_directory_path() /
                        ("wheeltwin_reset_hot_" + std::to_string(::getpid())));
  std::string error;
  ASSERT_TRUE(c.start(&error)) << error;
  ASSERT_TRUE(c.drive(80.0, 5.0, over_temperature)) << c.log();
  std::ofstream(c.fifo()) << "reset\n";
  EXPECT_FALSE(c.drive(80.0, 0.5, [](std::uint32_t f) { return !over_temperature(f); }))
      << "a reset with hot motors cleared the shutdown";
}

}  // namespace
}  // namespace wheeltwin::deploy
