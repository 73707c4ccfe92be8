// run_host against a stand-in for the runtime's host link (a LinkEndpoint in a thread that
// answers the handshake and sends telemetry at 20 Hz): the status it reports for what the
// chair says.
#include "wheeltwin/host/host_link.hpp"

#include <gtest/gtest.h>
#include <sodium.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::host {
namespace {

using namespace std::chrono_literals;

// a fixed number of commands of rest, then done
class RestSource final : public DriveSource {
 public:
  explicit RestSource(double seconds) : seconds_(seconds) {}
  HostMessage message(double) noexcept override { return {}; }
  bool done(double t_s) const noexcept override { return t_s >= seconds_; }

 private:
  double seconds_;
};

// the runtime's side: telemetry with mode and faults as set, silent after silent_after_s
struct FakeChair {
  std::unique_ptr<runtime::LinkEndpoint> ep;
  std::atomic<bool> stop{false};
  std::atomic<std::uint32_t> mode{1}, faults{0};
  double silent_after_s = 1e9;
  std::atomic<std::uint64_t> commands{0};
  std::thread thread;

  void run() {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; !stop.load(); ++k) {
      runtime::Frame f;
      runtime::OpenResult r{};
      while (ep->receive(&f, &r)) {
        runtime::CommandPayload c;
        if (r == runtime::OpenResult::kData && runtime::decode_payload(f, &c)) ++commands;
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (k % 10 == 0 && t < silent_after_s) {
        runtime::TelemetryPayload p;
        p.t_s = t;
        p.mode = mode.load();
        p.faults = faults.load();
        p.drive_enabled = 1;
        ep->send(p);
      }
      std::this_thread::sleep_for(5ms);
    }
  }
};

class HostLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(runtime::ensure_sodium());
    randombytes_buf(key_.data(), key_.size());
    std::string error;
    runtime::EndpointConfig a;  // the chair, on a free port
    chair_.ep = runtime::LinkEndpoint::open(a, key_, &error);
    ASSERT_TRUE(chair_.ep) << error;
    runtime::EndpointConfig h;
    h.peer_port = chair_.ep->bound_port();
    host_ = runtime::LinkEndpoint::open(h, key_, &error);
    ASSERT_TRUE(host_) << error;
  }
  // the chair sends to the host's port: reopen it there
  void start_chair() {
    runtime::EndpointConfig a;
    a.bind_port = chair_.ep->bound_port();
    a.peer_port = host_->bound_port();
    std::string error;
    chair_.ep.reset();
    chair_.ep = runtime::LinkEndpoint::open(a, key_, &error);
    ASSERT_TRUE(chair_.ep) << error;
    chair_.thread = std::thread([this] { chair_.run(); });
  }
  void TearDown() override {
    chair_.stop = true;
    if (chair_.thread.joinable()) chair_.thread.join();
  }
  HostOutcome drive(double seconds) {
    RestSource src(seconds);
    HostOptions o;
    o.connect_timeout_s = 1.0;
    o.link_timeout_s = 0.3;
    o.stop_timeout_s = 0.5;
    o.chair_label = "chair";
    std::atomic<bool> stop{false};
    return run_host(*host_, src, o, stop, nullptr);
  }

  runtime::LinkKey key_{};
  FakeChair chair_;
  std::unique_ptr<runtime::LinkEndpoint> host_;
};

TEST_F(HostLinkTest, AChairThatRunsWithoutFaultsIsOk) {
  start_chair();
  const HostOutcome r = drive(0.3);
  EXPECT_EQ(r.status, HostStatus::kOk) << r.cause;
  EXPECT_GT(chair_.commands.load(), 50u);  // 200 Hz through the handshake
  EXPECT_EQ(exit_code(r.status), 0);
}

TEST_F(HostLinkTest, AChairInManualModeIsRefusedWithTheReason) {
  chair_.mode = 0;
  start_chair();
  const HostOutcome r = drive(0.3);
  EXPECT_EQ(r.status, HostStatus::kRefused);
  EXPECT_NE(r.cause.find("mode switch is in manual"), std::string::npos) << r.cause;
  EXPECT_EQ(exit_code(r.status), 1);
}

TEST_F(HostLinkTest, RateLimitingWhileDrivingIsLimitedAndAnObstacleBeforeDrivingIsRefused) {
  start_chair();
  std::thread later([this] {
    std::this_thread::sleep_for(400ms);
    chair_.faults = runtime::kFaultAccelClipped;
  });
  HostOutcome r = drive(0.8);
  later.join();
  EXPECT_EQ(r.status, HostStatus::kLimited) << r.cause;
  EXPECT_NE(r.cause.find("accel_clipped (0x100)"), std::string::npos) << r.cause;
  chair_.faults = runtime::kFaultObstacle;
  r = drive(0.3);
  // ready needs no fault: the obstacle keeps it from driving at all
  EXPECT_EQ(r.status, HostStatus::kRefused) << r.cause;
  EXPECT_NE(r.cause.find("obstacle"), std::string::npos) << r.cause;
}

TEST_F(HostLinkTest, TelemetryThatStopsWhileDrivingIsALostLink) {
  chair_.silent_after_s = 0.5;
  start_chair();
  const HostOutcome r = drive(3.0);
  EXPECT_EQ(r.status, HostStatus::kLinkLost) << r.cause;
  EXPECT_EQ(exit_code(r.status), 3);
}

TEST_F(HostLinkTest, AWrongKeyIsNamedAsFailedAuthentication) {
  randombytes_buf(key_.data(), key_.size());  // the chair gets another key
  start_chair();
  const HostOutcome r = drive(0.3);
  EXPECT_EQ(r.status, HostStatus::kNoLink);
  EXPECT_NE(r.cause.find("failed authentication"), std::string::npos) << r.cause;
}

}  // namespace
}  // namespace wheeltwin::host
