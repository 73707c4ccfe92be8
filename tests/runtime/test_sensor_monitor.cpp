// The runtime's plausibility checks of finite sensor readings: clean readings of a chair
// driving hard on a slope pass, each impossible reading breaks its own rule, garbage is
// caught at once, and the supervisor latches the fault until the local reset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "runtime_rig.hpp"
#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/runtime/sensor_monitor.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

constexpr double kPeriod = 0.005;

// readings of a chair accelerating to 1 m/s while turning at 0.8 rad/s on a 6 deg slope,
// with the AHRS attitude updating at 50 Hz only (held in between)
struct CleanChair {
  double r_m = 0.1697, R_m = 0.27;
  control::Measurements at(double t) const {
    control::Measurements m;
    m.t_s = t;
    const double v = std::fmin(t, 1.0), v_int = t < 1.0 ? 0.5 * t * t : t - 0.5;
    const double w = 0.8 * std::fmin(t, 1.0), w_int = t < 1.0 ? 0.4 * t * t : 0.8 * (t - 0.5);
    m.wheel_speed_radps << (v + R_m * w) / r_m, (v - R_m * w) / r_m;
    m.wheel_angle_rad << (v_int + R_m * w_int) / r_m, (v_int - R_m * w_int) / r_m;
    m.gyro_body_radps << 0.0, 0.0, w;
    m.accel_body_mps2 << (t < 1.0 ? 1.0 : 0.0), v * w, 9.81;
    const double t_ahrs = std::floor(t * 50.0) / 50.0;
    const double yaw = t_ahrs < 1.0 ? 0.4 * t_ahrs * t_ahrs : 0.8 * (t_ahrs - 0.5);
    m.rpy_rad << 0.105 * std::sin(yaw), 0.105 * std::cos(yaw), control::wrap_angle(yaw);
    return m;
  }
};

TEST(SensorMonitor, ReadingsOfAChairDrivingHardOnASlopeArePlausible) {
  SensorMonitor mon;
  const CleanChair chair;
  std::uint32_t all = 0;
  for (int k = 0; k <= 4000; ++k) all |= mon.check(chair.at(k * kPeriod));
  EXPECT_EQ(all, kSensorOk);
}

TEST(SensorMonitor, EachImpossibleReadingBreaksItsOwnRule) {
  const CleanChair chair;
  struct Case {
    const char* what;
    void (*corrupt)(control::Measurements&);
    std::uint32_t expect;
  };
  const Case cases[] = {
      // (its step, with no impact, breaks the acceleration rule one sample later)
      {"wheel speed beyond the motors' reach",
       [](control::Measurements& m) { m.wheel_speed_radps.x() = 19.0; }, kSensorWheelSpeed},
      {"encoder angle jump", [](control::Measurements& m) { m.wheel_angle_rad.y() += 0.1; },
       kSensorWheelAngle},
      {"roll beyond the tilt bound", [](control::Measurements& m) { m.rpy_rad.x() = 0.6; },
       kSensorTilt},
      {"gyro beyond its bound", [](control::Measurements& m) { m.gyro_body_radps.x() = -7.0; },
       kSensorBodyRate},
      {"accelerometer beyond its full scale",
       [](control::Measurements& m) { m.accel_body_mps2.z() = 39.25; }, kSensorAccel},
      {"sample time going back", [](control::Measurements& m) { m.t_s -= 0.01; },
       kSensorTimeReversed},
  };
  for (const Case& c : cases) {
    SensorMonitor mon;
    for (int k = 0; k < 300; ++k) ASSERT_EQ(mon.check(chair.at(k * kPeriod)), kSensorOk) << k;
    control::Measurements m = chair.at(300 * kPeriod);
    c.corrupt(m);
    EXPECT_EQ(mon.check(m), c.expect) << c.what;
  }
  // a wheel speed step beyond the acceleration bound, angle consistent with it, no impact on
  // the accelerometer: caught in the sample after the step (which could have shown the impact)
  {
    SensorMonitor mon;
    for (int k = 0; k < 300; ++k) mon.check(chair.at(k * kPeriod));
    control::Measurements m = chair.at(300 * kPeriod);
    const double step = 4.0;  // 800 rad/s^2 over one period, bound 600
    m.wheel_speed_radps.x() += step;
    m.wheel_angle_rad.x() += 0.5 * step * kPeriod;
    EXPECT_EQ(mon.check(m), kSensorOk);
    control::Measurements next = chair.at(301 * kPeriod);
    next.wheel_speed_radps.x() += step;
    next.wheel_angle_rad.x() += 1.5 * step * kPeriod;
    EXPECT_EQ(mon.check(next), kSensorWheelAccel);
  }
  // an AHRS yaw step the gyro does not show: caught when the window closes (0.1 s)
  {
    SensorMonitor mon;
    std::uint32_t bits = kSensorOk;
    int k_seen = -1;
    for (int k = 0; k < 400 && k_seen < 0; ++k) {
      control::Measurements m = chair.at(k * kPeriod);
      if (k >= 300) m.rpy_rad.z() = control::wrap_angle(m.rpy_rad.z() + 0.2);
      bits = mon.check(m);
      if (bits != kSensorOk) k_seen = k;
    }
    EXPECT_EQ(bits, kSensorYawVsGyro);
    EXPECT_GE(k_seen, 300);
    EXPECT_LE(k_seen, 300 + 21);
  }
}

TEST(SensorMonitor, AnAccelerometerDrivenToItsFullScaleByAKerbDropIsPlausible) {
  // the right wheels dropping 50 mm land at sqrt(2 g 0.05) = 0.99 m/s; stopped within a few
  // millimetres of tyre that is 5-10 g, so the UM6 (+-4 g) reads its full scale on two axes
  // (the twin's kerb_drop_one_side_50mm at 3.63 s: -39.24, 1.17, 39.24 m/s^2, then 37 on z)
  const double full_scale = 4.0 * 9.81;
  EXPECT_WITHIN(SensorLimits{}.max_specific_force_mps2, full_scale,
                wheeltwin::testing::absolute(1e-12));
  const CleanChair chair;
  SensorMonitor mon;
  for (int k = 0; k < 300; ++k) ASSERT_EQ(mon.check(chair.at(k * kPeriod)), kSensorOk) << k;
  const double lsb = 1.7957e-3;  // the UM6's output step: a saturated reading rounds below
  const double rail = std::floor(full_scale / lsb) * lsb;
  const Eigen::Vector3d impact[] = {{-rail, 1.17, rail}, {-20.1, -0.17, 37.1}, {-9.2, 1.5, 25.8}};
  for (int i = 0; i < 3; ++i) {
    control::Measurements m = chair.at((300 + i) * kPeriod);
    m.accel_body_mps2 = impact[i];
    EXPECT_EQ(mon.check(m), kSensorOk) << i;
  }
}

// the drive wheels of the twin's kerb_climb_50mm at 1 m/s landing on the floor after the
// casters struck the kerb's face (SIL flight log, 0.950-0.965 s): spinning at 7.4 rad/s in
// the air, they are stopped by the tyres in two periods (608 and 818 rad/s^2, beyond the
// drive's 600) while the accelerometer reads the landing (z 6.5 -> 39.2 m/s^2)
struct KerbLanding {
  static constexpr int kSteady = 40;
  Eigen::Vector2d speed[4] = {{7.44, 7.38}, {4.40, 4.50}, {0.31, 0.31}, {-0.10, -0.10}};
  Eigen::Vector3d accel[4] = {
      {-1.3, 0.1, 6.5}, {-1.1, 0.1, 6.5}, {8.1, -0.1, 39.2}, {-8.7, 0.2, 35.5}};
  // the readings of sample k: steady before the landing, angles integrated from the speeds
  std::vector<control::Measurements> samples(bool with_impact) const {
    std::vector<control::Measurements> out;
    control::Measurements m;
    m.accel_body_mps2 = accel[0];
    m.wheel_speed_radps = speed[0];
    for (int k = 0; k < kSteady + 4; ++k) {
      const int j = std::clamp(k - kSteady + 1, 0, 3);
      const Eigen::Vector2d w0 = m.wheel_speed_radps;
      m.t_s = k * kPeriod;
      m.wheel_speed_radps = speed[j];
      if (k > 0) m.wheel_angle_rad += 0.5 * (w0 + m.wheel_speed_radps) * kPeriod;
      m.accel_body_mps2 = with_impact ? accel[j] : accel[0];
      out.push_back(m);
    }
    return out;
  }
};

TEST(SensorMonitor, AWheelStoppedByAKerbWithTheImpactFeltIsPlausibleAndWithoutItIsNot) {
  const KerbLanding kerb;
  {
    SensorMonitor mon;
    for (const control::Measurements& m : kerb.samples(true)) {
      EXPECT_EQ(mon.check(m), kSensorOk) << m.t_s;
    }
  }
  // the same encoder readings while the accelerometer feels nothing: an encoder fault, caught
  // one sample after the first step
  SensorMonitor mon;
  const std::vector<control::Measurements> quiet = kerb.samples(false);
  int k_seen = -1;
  for (int k = 0; k < static_cast<int>(quiet.size()) && k_seen < 0; ++k) {
    if (mon.check(quiet[k]) & kSensorWheelAccel) k_seen = k;
  }
  EXPECT_EQ(k_seen, KerbLanding::kSteady + 1);  // the first step is sample kSteady
  // an encoder that goes dead at 7.4 rad/s (speed 0, angle frozen) on a chair rolling on:
  // caught one sample after the drop
  SensorMonitor dead;
  const CleanChair chair;
  for (int k = 0; k < 300; ++k) ASSERT_EQ(dead.check(chair.at(k * kPeriod)), kSensorOk) << k;
  const control::Measurements last = chair.at(299 * kPeriod);
  std::uint32_t bits[2] = {};
  for (int i = 0; i < 2; ++i) {
    control::Measurements m = chair.at((300 + i) * kPeriod);
    m.wheel_speed_radps.setZero();
    m.wheel_angle_rad = last.wheel_angle_rad + 0.5 * last.wheel_speed_radps * kPeriod;
    m.accel_body_mps2.x() += 0.01 * i;  // the accelerometer's noise: not a repeated frame
    bits[i] = dead.check(m);
  }
  EXPECT_EQ(bits[0], kSensorOk);
  EXPECT_EQ(bits[1] & kSensorWheelAccel, kSensorWheelAccel);
}

TEST(SensorMonitor, NonFiniteReadingsAndGapsRestartTheComparisons) {
  const CleanChair chair;
  SensorMonitor mon;
  for (int k = 0; k < 100; ++k) mon.check(chair.at(k * kPeriod));
  control::Measurements m = chair.at(100 * kPeriod);
  m.wheel_angle_rad.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(mon.check(m), kSensorOk);  // the library's input checks report it
  // readings resume a second later: no comparison across the gap
  for (int k = 300; k < 600; ++k) EXPECT_EQ(mon.check(chair.at(k * kPeriod)), kSensorOk) << k;
}

TEST(SensorMonitor, ARepeatedSampleIsSkippedButAReadingFrozenWhileMovingIsCaught) {
  const CleanChair chair;
  SensorMonitor mon;
  for (int k = 0; k < 300; ++k) mon.check(chair.at(k * kPeriod));
  // the link hands the last frame on for up to max_sample_gap_s: no complaint
  control::Measurements frozen = chair.at(299 * kPeriod);
  int k = 300;
  for (; k < 303; ++k) {
    frozen.t_s = k * kPeriod;
    ASSERT_EQ(mon.check(frozen), kSensorOk) << k;
  }
  EXPECT_EQ(mon.check(chair.at(k * kPeriod)), kSensorOk);
  // frozen longer while the speeds say the wheels turn: the angles break their rule
  frozen = chair.at(k * kPeriod);
  std::uint32_t bits = kSensorOk;
  int k_seen = -1;
  for (int j = k + 1; j < k + 20 && k_seen < 0; ++j) {
    frozen.t_s = j * kPeriod;
    bits = mon.check(frozen);
    if (bits != kSensorOk) k_seen = j - k;
  }
  EXPECT_EQ(bits, kSensorWheelAngle);
  // the first comparison at or past the 20 ms gap (4 or 5 periods, as the clock rounds)
  EXPECT_GE(k_seen, 4);
  EXPECT_LE(k_seen, 5);
}

// uniform garbage over the fault injector's ranges (docs/faults.md), per channel
TEST(SensorMonitor, GarbageReadingsAreCaughtInTheirFirstPeriod) {
  const CleanChair chair;
  std::mt19937_64 rng(3);
  auto u = [&](double a) { return std::uniform_real_distribution<double>(-a, a)(rng); };
  const int trials = testing::scaled(10000);
  int worst_encoder = 0, worst_ahrs = 0;
  for (int trial = 0; trial < trials; ++trial) {
    for (const bool encoder : {true, false}) {
      SensorMonitor mon;
      for (int k = 0; k < 200; ++k) mon.check(chair.at(k * kPeriod));
      int periods = 0;
      for (int k = 200; k < 260; ++k) {
        control::Measurements m = chair.at(k * kPeriod);
        if (encoder) {
          m.wheel_angle_rad << u(100.0), u(100.0);
          m.wheel_speed_radps << u(30.0), u(30.0);
        } else {
          m.rpy_rad << u(M_PI), u(M_PI), u(M_PI);
          m.gyro_body_radps << u(10.0), u(10.0), u(10.0);
          m.accel_body_mps2 << u(40.0), u(40.0), u(40.0);
        }
        ++periods;
        if (mon.check(m) != kSensorOk) break;
      }
      int& worst = encoder ? worst_encoder : worst_ahrs;
      worst = std::max(worst, periods);
    }
  }
  std::printf(
      "[figures] %d garbage onsets per channel: caught after at most %d (encoder), %d "
      "(ahrs) periods\n",
      trials, worst_encoder, worst_ahrs);
  EXPECT_EQ(worst_encoder, 1);
  EXPECT_LE(worst_ahrs, 2);
}

TEST(SensorMonitor, InvalidLimitsAreRejectedWithTheRule) {
  SensorLimits l;
  EXPECT_EQ(validate(l), nullptr);
  l.window_s = 0.01;
  EXPECT_STREQ(validate(l), "window_s must be >= max_sample_gap_s");
  l = SensorLimits{};
  l.impact_mps2 = 0.0;
  EXPECT_STREQ(validate(l), "every sensor limit must be > 0 (timestamp_jitter_s >= 0)");
  l = SensorLimits{};
  l.max_tilt_rad = -1.0;
  EXPECT_STREQ(validate(l), "every sensor limit must be > 0 (timestamp_jitter_s >= 0)");
}

TEST(SafetySupervisor, SensorFaultLatchesTheDriveOffUntilTheLocalReset) {
  SafetySupervisor sup;
  SafetyInputs in;
  in.automatic = true;
  MotionCommand cmd{0.0, 0.5, 0.0, 0};
  auto step = [&](double t) {
    in.t_s = t;
    cmd.received_t_s = t;
    ++cmd.id;
    return sup.step(in, &cmd, kPeriod);
  };
  double t = 0.0;
  for (int k = 0; k < 100; ++k) {
    const SafetyOutput o = step(t += kPeriod);
    if (k >= 2) {
      ASSERT_FALSE(o.force_stop) << k;
    }
  }
  // one implausible sample: power cut at once
  in.sensor_faults = kSensorWheelAngle;
  SafetyOutput out = step(t += kPeriod);
  EXPECT_TRUE(out.force_stop);
  EXPECT_FALSE(out.drive_enable);
  EXPECT_TRUE(out.faults & kFaultSensor);
  // plausible again, commands keep coming: still latched; a reset during the fault is refused
  in.sensor_faults = kSensorOk;
  for (int k = 0; k < 400; ++k) ASSERT_FALSE(step(t += kPeriod).drive_enable) << k;
  in.sensor_faults = kSensorTilt;
  in.local_reset = true;
  EXPECT_FALSE(step(t += kPeriod).drive_enable);
  EXPECT_EQ(sup.sensor_fault_bits(), kSensorWheelAngle | kSensorTilt);
  // the local reset with plausible readings clears it; start-up runs again
  in.sensor_faults = kSensorOk;
  out = step(t += kPeriod);
  EXPECT_EQ(sup.sensor_fault_bits(), 0u);
  EXPECT_TRUE(out.faults & kFaultStartup);
  in.local_reset = false;
  for (int k = 0; k < 3; ++k) out = step(t += kPeriod);
  EXPECT_TRUE(out.drive_enable);
  EXPECT_FALSE(out.force_stop);
  EXPECT_EQ(sup.counters().sensor_fault_trips, 1u);
  EXPECT_EQ(sup.counters().sensor_fault_resets, 1u);
}

TEST(ChairController, ImplausibleEncoderReadingStopsTheChairAndHoldsIt) {
  testing::Rig rig;
  rig.sim.inputs().automatic = true;
  MotionCommand cmd{0.0, 0.6, 0.0, 0};
  auto drive = [&](double seconds, bool corrupt) {
    const int n = static_cast<int>(seconds / kPeriod + 0.5);
    for (int i = 0; i < n; ++i) {
      rig.t_s += kPeriod;
      cmd.received_t_s = rig.t_s;
      ++cmd.id;
      const bool ok = rig.sim.read(rig.t_s, &rig.sample);
      if (corrupt) rig.sample.meas.wheel_speed_radps.x() = 25.0;
      rig.last = rig.controller.step(rig.sample, ok, &cmd, rig.t_s);
      rig.sim.write(rig.last.actuation);
    }
  };
  drive(3.0, false);
  ASSERT_GT(rig.sim.body_speed_mps(), 0.5);
  drive(kPeriod, true);
  EXPECT_TRUE(rig.last.safety.faults & kFaultSensor);
  EXPECT_EQ(rig.last.sensor_checks & kSensorWheelSpeed, kSensorWheelSpeed);
  EXPECT_EQ(rig.last.actuation.pwm, Eigen::Vector2d::Constant(kPwmStop));
  EXPECT_FALSE(rig.last.actuation.drive_enable);
  // plausible readings again: the drive stays off (the brakes hold the chair on the twin)
  drive(3.0, false);
  EXPECT_TRUE(rig.last.safety.faults & kFaultSensor);
  EXPECT_FALSE(rig.last.actuation.drive_enable);
  EXPECT_EQ(rig.sim.counters().power_on_with_pwm_not_stop, 0u);
}

}  // namespace
}  // namespace wheeltwin::runtime
