#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "runtime_rig.hpp"
#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/host_inputs.hpp"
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

// trajectory mode: a straight reference along +y of a frame in which the chair stands at
// (2, 1) facing +y; from rest at 0.5 m/s^2 to 0.3 m/s
ReferenceSample straight_sample(double t) {
  const double t1 = 0.6;  // end of the ramp [s]
  const double s = t < t1 ? 0.25 * t * t : 0.09 + 0.3 * (t - t1);
  const double v = t < t1 ? 0.5 * t : 0.3;
  return {t, 2.0, 1.0 + s, 1.5707963267948966, v, 0.0, t < t1 ? 0.5 : 0.0, 0.0};
}

ReferencePayload straight_frame(double t0, double host_t) {
  ReferencePayload p;
  p.trajectory_id = 1;
  p.host_t_s = host_t;
  p.count = 2;
  p.anchor = {2.0, 1.0, 1.5707963267948966};
  p.samples = {straight_sample(t0), straight_sample(t0 + 0.005)};
  return p;
}

TEST(ChairController, TrajectoryModeTracksTheReceivedPathMappedByItsAnchor) {
  Rig rig;
  rig.sim.inputs().automatic = true;
  rig.run(0.05);  // start-up at rest (no command yet)
  HostInputs host;
  const double t0 = rig.t_s;
  for (double k = 0; k <= 50; k += 2) host.on_reference(straight_frame(k * 0.005, 0.0), t0);
  for (int i = 1; i <= 800; ++i) {  // 4 s: the reference reaches s = 1.11 m
    rig.t_s += rig.controller.period_s();
    host.on_reference(straight_frame((i + 50) * 0.005, i * 0.005), rig.t_s);
    const bool ok = rig.sim.read(rig.t_s, &rig.sample);
    rig.last = rig.controller.step(rig.sample, ok, host.command(), rig.t_s, host.reference());
    rig.sim.write(rig.last.actuation);
    ASSERT_EQ(rig.last.safety.faults & (kFaultWatchdog | kFaultReferenceDry), 0u) << i;
  }
  EXPECT_TRUE(rig.controller.following());
  // the simulated chair starts at the origin facing +x: the path is along its x
  const double s_ref = straight_sample(4.0).y_m - 1.0;
  std::printf("trajectory mode: chair at x %.4f m, y %.4f m; reference s %.4f m\n",
              rig.sim.pose_P().x(), rig.sim.pose_P().y(), s_ref);
  EXPECT_WITHIN(rig.sim.pose_P().x(), s_ref, absolute(0.02));
  EXPECT_WITHIN(rig.sim.pose_P().y(), 0.0, absolute(0.01));
}

TEST(ChairController, SamplesRunningDryStopTheChairWithReferenceDry) {
  // the host keeps sending (the link is alive) but no new samples: past the newest one the
  // chair brakes to rest and says why
  Rig rig;
  rig.sim.inputs().automatic = true;
  rig.run(0.05);
  HostInputs host;
  const double t0 = rig.t_s;
  for (double k = 0; k <= 200; k += 2) host.on_reference(straight_frame(k * 0.005, 0.0), t0);
  const ReferencePayload last = straight_frame(200 * 0.005, 0.0);
  double dry_at = -1.0;
  for (int i = 1; i <= 600; ++i) {
    rig.t_s += rig.controller.period_s();
    host.on_reference(last, rig.t_s);
    const bool ok = rig.sim.read(rig.t_s, &rig.sample);
    rig.last = rig.controller.step(rig.sample, ok, host.command(), rig.t_s, host.reference());
    rig.sim.write(rig.last.actuation);
    if (dry_at < 0.0 && (rig.last.safety.faults & kFaultReferenceDry) != 0) dry_at = i * 0.005;
  }
  // the newest sample is at 1.005 s: the first period past it is the dry one
  EXPECT_WITHIN(dry_at, 1.01, absolute(0.0026));
  EXPECT_FALSE(rig.controller.following());
  EXPECT_WITHIN(rig.sim.body_speed_mps(), 0.0, absolute(0.01));
}

// 1e6 periods back to back (simulated time, in a SCHED_FIFO thread where permitted): heap
// allocations after warm-up. The step times and the steps longer than a period are printed as
// figures, not asserted: a loaded machine stalls any thread now and then (the loop's timing
// is measured by bench_recorder, with and without the flight log)
TEST(ChairController, MillionCyclesBackToBackAllocateNothingAndKeepAUsableCommand) {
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
