#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "runtime_rig.hpp"
#include "wheeltwin/runtime/link_hardware.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::Rig;
using wheeltwin::testing::absolute;

constexpr double kPeriod = 0.005;

TEST(SafetySupervisor, StartsInManualAndResetsPwmToStopBeforeDrivePower) {
  Rig rig;
  const StepReport& first = rig.step();
  EXPECT_EQ(first.safety.mode, Mode::kManual);
  EXPECT_FALSE(first.actuation.drive_enable);
  EXPECT_EQ(first.actuation.pwm, Eigen::Vector2d::Constant(kPwmStop));
  const StepReport& second = rig.step();
  EXPECT_TRUE(second.actuation.drive_enable);
  EXPECT_EQ(second.actuation.pwm, Eigen::Vector2d::Constant(kPwmStop));
  rig.drive_manual(0.5, 1.0);
  EXPECT_EQ(rig.sim.counters().power_on_with_pwm_not_stop, 0u);
  EXPECT_GT(rig.sim.body_speed_mps(), 0.2);
}

TEST(SafetySupervisor, JoystickDeflectedAtSwitchOnGivesNoMotionUntilNeutral) {
  Rig rig;
  rig.sim.inputs().joystick.y() = 0.6;
  rig.run(2.0);
  EXPECT_WITHIN(rig.sim.body_speed_mps(), 0.0, absolute(1e-3));
  EXPECT_TRUE(rig.last.safety.faults & kFaultJoystickNotNeutral);
  rig.drive_manual(0.6, 2.0);
  EXPECT_GT(rig.sim.body_speed_mps(), 0.4);
}

TEST(SafetySupervisor, ObstacleStopOverridesManualAndAutomaticCommands) {
  for (const bool automatic : {false, true}) {
    Rig rig;
    MotionCommand cmd{0.0, 0.6, 0.0, 1};
    if (automatic) {
      rig.sim.inputs().automatic = true;
      for (int i = 0; i < 600; ++i) {
        cmd.received_t_s = rig.t_s;
        ++cmd.id;
        rig.step(&cmd);
      }
    } else {
      rig.drive_manual(0.6, 3.0);
    }
    ASSERT_GT(rig.sim.body_speed_mps(), 0.45);
    rig.sim.inputs().range_m[2] = 0.3;
    // the setpoint ramps down at the emergency deceleration (2 m/s^2): 0.3 s from 0.6 m/s
    for (int i = 0; i < 400; ++i) {
      cmd.received_t_s = rig.t_s;
      ++cmd.id;
      rig.step(&cmd);
      if (i >= 60) {
        EXPECT_EQ(rig.last.safety.setpoint.x(), 0.0) << "step " << i;
      }
    }
    EXPECT_TRUE(rig.last.safety.faults & kFaultObstacle);
    EXPECT_WITHIN(rig.sim.body_speed_mps(), 0.0, absolute(0.02));
  }
}

// e-stop pressed at a random instant: the next written PWM is stop and power is off, so the
// latency is at most one period; worst of 1e4 trials
TEST(SafetySupervisor, EstopStopsThePwmWithinOnePeriod) {
  Rig rig;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> phase(1e-9, kPeriod);
  const int trials = testing::scaled(10000);
  double worst_s = 0.0;
  int late = 0;
  for (int k = 0; k < trials; ++k) {
    rig.drive_manual(0.4, 0.05);
    ASSERT_LT(rig.last.actuation.pwm.x(), kPwmStop);
    const double pressed = rig.t_s + phase(rng);
    rig.sim.inputs().estop = true;
    // the next period reads the button and writes
    const StepReport& r = rig.step();
    const double latency = rig.t_s - pressed;
    worst_s = std::max(worst_s, latency);
    const bool stopped = r.actuation.pwm == Eigen::Vector2d::Constant(kPwmStop) &&
                         !r.actuation.drive_enable && rig.sim.applied().pwm.x() == kPwmStop;
    late += !stopped || latency > kPeriod;
    rig.sim.inputs().estop = false;
    rig.sim.inputs().joystick.setZero();
  }
  std::printf(
      "[figures] e-stop to PWM stop: worst %.3f ms over %d trials (period %.1f ms), %d late\n",
      worst_s * 1e3, trials, kPeriod * 1e3, late);
  EXPECT_EQ(late, 0);
  EXPECT_LE(worst_s, kPeriod);
}

TEST(SafetySupervisor, AutomaticCommandsInManualModeAreNeverApplied) {
  Rig rig;
  rig.sim.inputs().joystick.setZero();
  const int n = testing::scaled(100000);
  MotionCommand cmd{0.0, 0.8, 0.3, 0};
  double max_setpoint = 0.0;
  for (int i = 0; i < n; ++i) {
    cmd.received_t_s = rig.t_s;
    ++cmd.id;
    rig.step(&cmd);
    max_setpoint = std::max(max_setpoint, rig.last.safety.setpoint.cwiseAbs().maxCoeff());
  }
  const std::uint64_t applied = rig.controller.supervisor().counters().automatic_commands_applied;
  std::printf("[figures] %d automatic commands in manual mode: %llu applied, max |setpoint| %g\n",
              n, static_cast<unsigned long long>(applied), max_setpoint);
  EXPECT_EQ(applied, 0u);
  EXPECT_EQ(max_setpoint, 0.0);
  EXPECT_WITHIN(rig.sim.body_speed_mps(), 0.0, absolute(1e-6));
  // the control: the same commands in automatic mode are applied
  rig.sim.inputs().automatic = true;
  for (int i = 0; i < 100; ++i) {
    cmd.received_t_s = rig.t_s;
    ++cmd.id;
    rig.step(&cmd);
  }
  EXPECT_GT(rig.controller.supervisor().counters().automatic_commands_applied, 0u);
}

// 1e4 random temperature / reset sequences, inputs passed through the link's sensor payload:
// the latch opens only in a step with the local reset pressed and the motors cooled
TEST(SafetySupervisor, OverTemperatureShutdownUnlatchesOnlyWithTheLocalReset) {
  const SafetyLimits lim;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> temp(40.0, 75.0);
  std::bernoulli_distribution coin(0.3);
  const int sequences = testing::scaled(10000);
  std::uint64_t unlatch_without_local = 0, legitimate_resets = 0, trips = 0;
  for (int s = 0; s < sequences; ++s) {
    SafetySupervisor sup(lim);
    for (int k = 0; k < 40; ++k) {
      // the sub-controller's payload: whatever it says, it carries no reset
      SensorPayload p;
      p.motor_temp_C = {temp(rng), coin(rng) ? temp(rng) : 30.0};
      p.automatic = coin(rng);
      p.estop = coin(rng) && coin(rng);
      SensorSample sample;
      to_sample(p, 0.005 * k, &sample);
      const bool local = coin(rng);
      sample.safety.local_reset = local;
      MotionCommand cmd{0.005 * k, 0.2, 0.0, static_cast<std::uint64_t>(k + 1)};
      const bool before = sup.over_temperature_latched();
      const SafetyOutput out = sup.step(sample.safety, &cmd, 0.005);
      const bool after = sup.over_temperature_latched();
      if (before && !after) {
        const bool cooled = sample.safety.motor_temp_C.maxCoeff() <
                            lim.over_temperature_C - lim.temperature_hysteresis_C;
        if (!local || !cooled) ++unlatch_without_local;
        ++legitimate_resets;
      }
      if (after) {
        EXPECT_TRUE(out.force_stop);
        EXPECT_FALSE(out.drive_enable);
      }
    }
    trips += sup.counters().over_temperature_trips;
  }
  std::printf(
      "[figures] %d temperature/reset sequences: %llu trips, %llu local resets, %llu "
      "un-latches without the local reset\n",
      sequences, static_cast<unsigned long long>(trips),
      static_cast<unsigned long long>(legitimate_resets),
      static_cast<unsigned long long>(unlatch_without_local));
  EXPECT_EQ(unlatch_without_local, 0u);
  EXPECT_GT(legitimate_resets, 0u);
}

// missing, stale, invalid and non-finite commands: the setpoint is zero within 0.5 s and stays
TEST(SafetySupervisor, CommandWatchdogRampsToStopWithinHalfASecondAndHolds) {
  enum Fault { kMissing, kStale, kInvalid, kNonFinite };
  for (const Fault fault : {kMissing, kStale, kInvalid, kNonFinite}) {
    Rig rig;
    rig.sim.inputs().automatic = true;
    MotionCommand cmd{0.0, 1.0, 0.5, 0};
    for (int i = 0; i < 800; ++i) {
      cmd.received_t_s = rig.t_s;
      ++cmd.id;
      rig.step(&cmd);
    }
    ASSERT_WITHIN(rig.last.safety.setpoint.x(), 1.0, absolute(1e-9));
    const double t_fault = rig.t_s;
    double stopped_at = -1.0;
    for (int i = 0; i < 400; ++i) {
      const MotionCommand* given = &cmd;
      switch (fault) {
        case kMissing:
          given = nullptr;
          break;
        case kStale:
          break;  // the last command, never renewed
        case kInvalid:
          cmd = {rig.t_s, 5.0, 0.0, cmd.id + 1};
          break;
        case kNonFinite:
          cmd = {rig.t_s, std::nan(""), 0.0, cmd.id + 1};
          break;
      }
      rig.step(given);
      if (stopped_at < 0.0 && rig.last.safety.setpoint.isZero(0.0)) stopped_at = rig.t_s;
      if (stopped_at >= 0.0) {
        EXPECT_TRUE(rig.last.safety.setpoint.isZero(0.0));
      }
    }
    // a stale command is recognised command_timeout_s after it arrived, the others at once
    const double limit = rig.config.safety.watchdog_stop_s +
                         (fault == kStale ? rig.config.safety.command_timeout_s : 0.0);
    std::printf("[figures] watchdog case %d: setpoint zero %.3f s after the last good command\n",
                static_cast<int>(fault), stopped_at - t_fault);
    ASSERT_GE(stopped_at, 0.0);
    EXPECT_LE(stopped_at - t_fault, limit + 1e-9);
    EXPECT_TRUE(rig.last.safety.faults & kFaultWatchdog);
    EXPECT_WITHIN(rig.sim.body_speed_mps(), 0.0, absolute(0.02));
  }
}

TEST(SafetySupervisor, LoopOverrunZeroesThePwm) {
  Rig rig;
  rig.drive_manual(0.5, 1.0);
  ASSERT_LT(rig.last.actuation.pwm.x(), kPwmStop);
  rig.step_at(rig.t_s + 0.06);
  EXPECT_TRUE(rig.last.safety.faults & kFaultOverrun);
  EXPECT_EQ(rig.last.actuation.pwm, Eigen::Vector2d::Constant(kPwmStop));
}

TEST(SafetySupervisor, SubControllerPwmWatchdogStopsASilentMainController) {
  Rig rig;
  rig.drive_manual(0.5, 1.0);
  ASSERT_LT(rig.sim.applied().pwm.x(), kPwmStop);
  rig.sim.advance(rig.t_s + 0.1);
  EXPECT_EQ(rig.sim.applied().pwm, Eigen::Vector2d::Constant(kPwmStop));
  EXPECT_EQ(rig.sim.counters().pwm_watchdog_trips, 1u);
}

TEST(SafetySupervisor, SetpointObeysTheAccelerationAndEmergencyDecelerationLimits) {
  Rig rig;
  rig.sim.inputs().joystick.setZero();
  rig.run(0.05);
  rig.sim.inputs().joystick.y() = 1.0;
  double max_accel = 0.0;
  double prev = rig.last.safety.setpoint.x();
  for (int i = 0; i < 400; ++i) {
    rig.step();
    max_accel = std::max(max_accel, (rig.last.safety.setpoint.x() - prev) / kPeriod);
    prev = rig.last.safety.setpoint.x();
  }
  EXPECT_WITHIN(prev, rig.config.safety.speed_limit_mps, absolute(1e-12));
  EXPECT_WITHIN(max_accel, rig.config.safety.accel_limit_mps2, absolute(1e-9));
  rig.sim.inputs().range_m[0] = 0.25;
  double max_decel = 0.0;
  for (int i = 0; i < 200; ++i) {
    rig.step();
    max_decel = std::max(max_decel, (prev - rig.last.safety.setpoint.x()) / kPeriod);
    prev = rig.last.safety.setpoint.x();
  }
  EXPECT_WITHIN(max_decel, rig.config.safety.emergency_decel_mps2, absolute(1e-9));
}

// automatic mode, past start-up, with one command per period
struct AutomaticSupervisor {
  SafetySupervisor sup;
  SafetyInputs in;
  MotionCommand cmd;
  AutomaticSupervisor() {
    in.automatic = true;
    for (int i = 0; i < 3; ++i) step(0.0, 0.0);
  }
  SafetyOutput step(double v, double w) {
    in.t_s += kPeriod;
    cmd = MotionCommand{in.t_s, v, w, cmd.id + 1};
    return sup.step(in, &cmd, kPeriod);
  }
};

TEST(SafetySupervisor, ACommandBeyondTheSpeedOrYawLimitIsFlaggedOutOfRangeBesidesTheWatchdog) {
  AutomaticSupervisor a;
  const SafetyOutput ok = a.step(0.0, 0.0);
  EXPECT_EQ(ok.faults & (kFaultWatchdog | kFaultCommandRange), 0u);
  const SafetyOutput fast = a.step(1.2, 0.0);
  EXPECT_TRUE(fast.faults & kFaultWatchdog);
  EXPECT_TRUE(fast.faults & kFaultCommandRange);
  const SafetyOutput turning = a.step(0.0, -1.26);
  EXPECT_TRUE(turning.faults & kFaultCommandRange);
  // a stale command trips the watchdog but is not out of range
  a.step(0.0, 0.0);
  a.in.t_s += 1.0;
  const SafetyOutput stale = a.sup.step(a.in, &a.cmd, kPeriod);
  EXPECT_TRUE(stale.faults & kFaultWatchdog);
  EXPECT_FALSE(stale.faults & kFaultCommandRange);
  EXPECT_STREQ(fault_name(kFaultCommandRange), "command_out_of_range");
}

TEST(SafetySupervisor, ASetpointHeldBackByTheAccelerationLimitsIsFlaggedClipped) {
  AutomaticSupervisor a;
  // within the limits: 1 m/s^2 and 2 rad/s^2 are 0.005 m/s and 0.01 rad/s per period
  SafetyOutput o = a.step(0.005, 0.01);
  EXPECT_EQ(o.faults & (kFaultAccelClipped | kFaultYawAccelClipped), 0u);
  o = a.step(0.5, 0.01);
  EXPECT_TRUE(o.faults & kFaultAccelClipped);
  EXPECT_FALSE(o.faults & kFaultYawAccelClipped);
  EXPECT_WITHIN(o.setpoint.x(), 0.01, absolute(1e-12));
  o = a.step(o.setpoint.x(), 0.5);
  EXPECT_FALSE(o.faults & kFaultAccelClipped);
  EXPECT_TRUE(o.faults & kFaultYawAccelClipped);
  // stopping for a fault is the fault's, not a clip
  a.in.range_m[0] = 0.2;
  o = a.step(0.5, 0.0);
  EXPECT_TRUE(o.faults & kFaultObstacle);
  EXPECT_EQ(o.faults & (kFaultAccelClipped | kFaultYawAccelClipped), 0u);
}

TEST(SafetySupervisor, LimitsThatCannotStopWithinTheWatchdogTimeAreInvalid) {
  SafetyLimits l;
  EXPECT_EQ(validate(l), nullptr);
  l.speed_limit_mps = 1.5;
  ASSERT_NE(validate(l), nullptr);
  EXPECT_NE(std::string(validate(l)).find("watchdog_stop_s"), std::string::npos);
  l = SafetyLimits{};
  l.over_temperature_C = 80.0;
  EXPECT_NE(validate(l), nullptr);
}

}  // namespace
}  // namespace wheeltwin::runtime
