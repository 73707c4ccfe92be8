#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "link_endpoints.hpp"
#include "link_pair.hpp"
#include "runtime_rig.hpp"
#include "wheeltwin/runtime/command_link.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"
#include "wheeltwin/runtime/link_hardware.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::open_endpoint;
using testing::test_key;
using wheeltwin::testing::relative;

// a pair of loopback ports unlikely to clash with another test process
std::uint16_t base_port(int offset) {
  return static_cast<std::uint16_t>(20000 + (::getpid() % 2000) * 8 + offset);
}

TEST(LinkEndpoint, TypedFramesTravelOverLoopbackAfterTheHandshake) {
  const LinkKey key = test_key(9);
  auto a = open_endpoint(base_port(0), base_port(1), key);
  auto b = open_endpoint(base_port(1), base_port(0), key);
  ASSERT_TRUE(a && b);
  Frame f;
  OpenResult r{};
  int received = 0;
  for (int i = 0; i < 200 && received == 0; ++i) {
    a->send(CommandPayload{0.2, 0.1});
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    while (b->receive(&f, &r)) {
      CommandPayload c;
      if (r == OpenResult::kData && decode_payload(f, &c)) {
        ++received;
        EXPECT_EQ(c.v_mps, 0.2);
      }
    }
    while (a->receive(&f, &r)) {
    }
  }
  EXPECT_GT(received, 0);
  EXPECT_TRUE(b->session().bound());
}

// HIL shape: another process (here a thread) plays the sub-controller over the link with the
// simulated plant; the runtime drives it through LinkHardware
TEST(LinkHardware, ARemoteSubControllerIsDrivenOverTheLink) {
  const LinkKey key = test_key(6);
  const std::uint16_t main_port = base_port(4), sub_port = base_port(5);
  auto main_ep = open_endpoint(main_port, sub_port, key);
  auto sub_ep = open_endpoint(sub_port, main_port, key);
  ASSERT_TRUE(main_ep && sub_ep);
  const RuntimeConfig cfg = testing::default_config();
  LinkHardware hw(std::move(main_ep), 0.02);
  ChairController controller;
  ASSERT_EQ(controller.configure(cfg), control::Status::kOk);
  std::atomic<bool> done{false};
  double sub_speed = 0.0;

  // the sub-controller: sample the plant every 5 ms, apply actuation frames
  std::thread sub([&] {
    SimulatedHardware plant(testing::plant_for(cfg));
    Frame f;
    OpenResult r{};
    const auto start = std::chrono::steady_clock::now();
    while (!done.load()) {
      const double t =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      plant.inputs().joystick.y() = t > 0.3 ? 0.5 : 0.0;
      SensorSample s;
      plant.read(t, &s);
      sub_ep->send(to_payload(s));
      while (sub_ep->receive(&f, &r)) {
        ActuationPayload a;
        if (r == OpenResult::kData && decode_payload(f, &a)) {
          plant.write(Actuation{Eigen::Vector2d(a.pwm[0], a.pwm[1]), a.drive_enable});
        }
      }
      sub_speed = plant.body_speed_mps();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });

  LoopStats stats;
  const std::atomic<bool> stop{false};
  double t0 = -1.0;
  SensorSample sample;
  run_fixed_rate(
      controller.period_s(), 500, stop,
      [&](double t) {
        if (t0 < 0.0) t0 = t - controller.period_s();
        const bool ok = hw.read(t - t0, &sample);
        hw.write(controller.step(sample, ok, nullptr, t - t0).actuation);
      },
      &stats);
  done.store(true);
  sub.join();
  std::printf(
      "[figures] HIL over loopback: sub-controller speed %.3f m/s after 2.5 s (joystick 0.5)\n",
      sub_speed);
  EXPECT_WITHIN(sub_speed, 0.5 * cfg.safety.speed_limit_mps, relative(0.1));
}

}  // namespace
}  // namespace wheeltwin::runtime
