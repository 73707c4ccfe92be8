#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "runtime_rig.hpp"
#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::Rig;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

TEST(ChairController, ManualDriveReachesTheJoystickSpeedWithForwardPwmBelowFifty) {
  Rig rig;
  rig.drive_manual(0.5, 4.0);
  const double v_expected = 0.5 * rig.config.safety.speed_limit_mps;
  EXPECT_WITHIN(rig.sim.body_speed_mps(), v_expected, relative(0.02));
  EXPECT_LT(rig.last.actuation.pwm.x(), kPwmStop);
  EXPECT_LT(rig.last.actuation.pwm.y(), kPwmStop);
  // straight: both wheels alike, the heading unchanged
  EXPECT_WITHIN(rig.sim.pose_P().z(), 0.0, absolute(1e-6));
  // backwards: PWM above 50
  rig.sim.inputs().joystick.y() = -0.3;
  rig.run(3.0);
  EXPECT_WITHIN(rig.sim.body_speed_mps(), -0.3 * rig.config.safety.speed_limit_mps, relative(0.03));
  EXPECT_GT(rig.last.actuation.pwm.x(), kPwmStop);
}

TEST(ChairController, AutomaticCommandTurnsTheChairAtTheCommandedYawRate) {
  Rig rig;
  rig.sim.inputs().automatic = true;
  MotionCommand cmd{0.0, 0.3, 0.4, 0};
  for (int i = 0; i < 1200; ++i) {
    cmd.received_t_s = rig.t_s;
    ++cmd.id;
    rig.step(&cmd);
  }
  const control::PlatformParams& p = rig.config.loop.platform;
  const Eigen::Vector2d w = rig.sim.wheel_speed_radps();
  EXPECT_WITHIN(0.5 * p.r_m * (w.x() + w.y()), 0.3, relative(0.03));
  EXPECT_WITHIN(p.r_m * (w.x() - w.y()) / (2 * p.R_m), 0.4, relative(0.03));
}

// after a stop (here: samples missing for 50 ms while turning) the library restarts from its
// estimate; its heading must stay the AHRS's, not add the yaw turned so far a second time
TEST(ChairController, RestartAfterMissingSamplesKeepsTheHeadingOfTheAhrs) {
  Rig rig;
  rig.sim.inputs().automatic = true;
  MotionCommand cmd{0.0, 0.3, 0.4, 0};
  const auto drive = [&](int periods, bool samples) {
    for (int i = 0; i < periods; ++i) {
      rig.t_s += rig.controller.period_s();
      cmd.received_t_s = rig.t_s;
      ++cmd.id;
      const bool ok = rig.sim.read(rig.t_s, &rig.sample) && samples;
      rig.last = rig.controller.step(rig.sample, ok, &cmd, rig.t_s);
      rig.sim.write(rig.last.actuation);
    }
  };
  drive(600, true);  // 3 s at 0.4 rad/s: 1.2 rad turned
  drive(10, false);
  drive(200, true);
  const double truth = rig.sim.pose_P().z();
  const double estimate = rig.controller.loop().state().pose_P.z();
  std::printf("heading after the restart: true %.4f rad, estimate %.4f rad\n", truth, estimate);
  EXPECT_GT(truth, 1.5);
  EXPECT_WITHIN(estimate, truth, absolute(0.02));
}

// 1e6 periods back to back (simulated time, in a SCHED_FIFO thread where permitted):
// per-step time, steps longer than a period, and heap allocations after warm-up
TEST(ChairController, MillionCyclesBackToBackAllocateNothingAndFitThePeriod) {
  std::thread worker([] {
    setup_realtime(80);
    Rig rig;
    rig.sim.inputs().automatic = true;
    MotionCommand cmd{0.0, 0.4, 0.2, 0};
    rig.run(0.5, &cmd);
    const int n = testing::scaled(1000000);
    JitterStats step_time;
    std::uint64_t misses = 0;
    std::uint64_t allocations = 0;
    double total_ns = 0.0;
    {
      wheeltwin::testing::AllocationCounter counter;
      for (int i = 0; i < n; ++i) {
        // a command every fourth period (50 Hz host), a speed change every 4 s
        if (i % 4 == 0) {
          cmd.received_t_s = rig.t_s;
          cmd.v_mps = (i / 800) % 2 ? 0.6 : -0.3;
          ++cmd.id;
        }
        const auto t0 = std::chrono::steady_clock::now();
        rig.step(&cmd);
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::steady_clock::now() - t0)
                            .count();
        step_time.add(ns);
        total_ns += static_cast<double>(ns);
        misses += ns > static_cast<std::int64_t>(rig.controller.period_s() * 1e9);
      }
      allocations = counter.count();
    }
    std::printf(
        "[figures] %d back-to-back cycles (controller + simulated plant): step time mean "
        "%.2f us, p99 < %.0f us, p99.9 < %.0f us, max %.1f us, %llu over the period, %llu heap "
        "allocations\n",
        n, total_ns / n * 1e-3, step_time.quantile_s(0.99) * 1e6, step_time.quantile_s(0.999) * 1e6,
        step_time.max_s() * 1e6, static_cast<unsigned long long>(misses),
        static_cast<unsigned long long>(allocations));
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(misses, 0u);
    EXPECT_TRUE(control::is_usable(rig.last.command.status));
  });
  worker.join();
}

TEST(JitterStats, QuantilesFollowTheSamples) {
  JitterStats s;
  for (int i = 0; i < 1000; ++i) s.add(i * 1000 + 500);  // 0.5 us .. 999.5 us
  EXPECT_WITHIN(s.quantile_s(0.5), 500e-6, absolute(1.001e-6));
  EXPECT_WITHIN(s.quantile_s(0.99), 990e-6, absolute(1.001e-6));
  EXPECT_WITHIN(s.max_s(), 999.5e-6, absolute(1e-12));
}

}  // namespace
}  // namespace wheeltwin::runtime
