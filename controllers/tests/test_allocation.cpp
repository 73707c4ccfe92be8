// Every law in law_names(), through ControlLoop: no heap allocation per step after warm-up,
// and non-finite or stale inputs give zero torque and an error status in the same period.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;

namespace {

constexpr double kRate = 200.0;

// a chair driving a 0.5 m/s, 0.2 rad/s circle 5 cm beside its reference
struct Drive {
  wc::ConstantSpeedTrajectory ref{Eigen::Vector3d(0.0, 0.0, 0.0), 0.5, 0.2};
  wc::PlatformParams p = wc::models::example_platform();
  Eigen::Vector3d start{0.0, 0.05, 0.0};

  wc::Reference reference(int k) const { return ref.at(k / kRate); }
  wc::Oracle oracle(int k) const {
    wc::Oracle o;
    const wc::Reference r = reference(k);
    o.pose_P = r.pose + Eigen::Vector3d(0.0, 0.05, 0.0);
    o.eta = r.eta;
    o.bristle_m = Eigen::Vector2d(1e-4, 1e-4);
    o.normal_load_N = Eigen::Vector2d(600.0, 600.0);
    return o;
  }
  wc::Measurements measurements(int k) const {
    wc::Measurements m;
    m.t_s = k / kRate;
    const wc::Reference r = reference(k);
    m.wheel_speed_radps = wc::wheel_speeds_radps(p, r.eta);
    m.wheel_angle_rad = m.wheel_speed_radps * m.t_s;
    m.rpy_rad = {0.0, 0.0, r.pose.z()};
    m.gyro_body_radps = {0.0, 0.0, r.eta.y()};
    return m;
  }
};

wc::LoopConfig loop_config(wc::StateSource source) {
  wc::LoopConfig c;
  c.platform = wc::models::example_platform();
  c.rate_hz = kRate;
  c.state_source = source;
  return c;
}

}  // namespace

TEST(EveryLaw, StepAllocatesNothingAfterWarmUp) {
  const Drive drive;
  for (const char* name : wc::law_names()) {
    for (const wc::StateSource source : {wc::StateSource::kEstimated, wc::StateSource::kOracle}) {
      wc::ControlLoop loop;
      ASSERT_EQ(loop.configure(loop_config(source), name, wc::GainSet{}), wc::Status::kOk) << name;
      // slip laws need bristle states and loads, which only the oracle gives
      if (source == wc::StateSource::kEstimated && loop.law()->needs_friction_state()) continue;
      ASSERT_EQ(loop.reset(drive.start, 0.0), wc::Status::kOk);
      for (int k = 1; k <= 5; ++k) {
        const wc::Oracle o = drive.oracle(k);
        loop.step(drive.measurements(k), &o, drive.reference(k));
      }
      wheeltwin::testing::AllocationCounter counter;
      for (int k = 6; k <= 400; ++k) {
        const wc::Oracle o = drive.oracle(k);
        const wc::Command c = loop.step(drive.measurements(k), &o, drive.reference(k));
        EXPECT_TRUE(wc::is_usable(c.status)) << name << " step " << k;
      }
      EXPECT_EQ(counter.count(), 0u) << name;
    }
  }
}

TEST(EveryLaw, NonFiniteOrStaleInputStopsWithinOnePeriodAndRecovers) {
  const Drive drive;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* name : wc::law_names()) {
    wc::ControlLoop loop;
    ASSERT_EQ(loop.configure(loop_config(wc::StateSource::kOracle), name, wc::GainSet{}),
              wc::Status::kOk);
    ASSERT_EQ(loop.reset(drive.start, 0.0), wc::Status::kOk);
    int k = 0;
    auto good_steps = [&](int n) {
      wc::Command c;
      for (int i = 0; i < n; ++i) {
        ++k;
        const wc::Oracle o = drive.oracle(k);
        c = loop.step(drive.measurements(k), &o, drive.reference(k));
      }
      return c;
    };
    auto expect_stop = [&](const wc::Command& c, wc::Status why, const std::string& what) {
      EXPECT_EQ(c.status, why) << name << ": " << what;
      EXPECT_WITHIN(c.torque_Nm.x(), 0.0, absolute(0.0));
      EXPECT_WITHIN(c.torque_Nm.y(), 0.0, absolute(0.0));
    };
    const wc::Command running = good_steps(40);
    EXPECT_TRUE(wc::is_usable(running.status)) << name;
    EXPECT_GT(running.torque_Nm.norm(), 0.0) << name;

    // non-finite measurement, reference and oracle fields
    ++k;
    wc::Measurements m = drive.measurements(k);
    wc::Oracle o = drive.oracle(k);
    m.wheel_speed_radps.x() = nan;
    expect_stop(loop.step(m, &o, drive.reference(k)), wc::Status::kNonFiniteInput, "nan speed");
    m = drive.measurements(k);
    m.rpy_rad.z() = inf;
    expect_stop(loop.step(m, &o, drive.reference(k)), wc::Status::kNonFiniteInput, "inf yaw");
    wc::Reference r = drive.reference(k);
    r.eta.y() = nan;
    expect_stop(loop.step(drive.measurements(k), &o, r), wc::Status::kNonFiniteInput, "nan ref");
    o.bristle_m.x() = nan;
    expect_stop(loop.step(drive.measurements(k), &o, drive.reference(k)),
                wc::Status::kNonFiniteInput, "nan oracle");
    EXPECT_TRUE(wc::is_usable(good_steps(1).status)) << name << " recovers after non-finite";

    // stale: the same time again, then a gap longer than max_input_age_s
    const wc::Oracle same = drive.oracle(k);
    expect_stop(loop.step(drive.measurements(k), &same, drive.reference(k)),
                wc::Status::kStaleInput, "repeated time");
    k += 40;  // 0.2 s gap > 0.05 s
    const wc::Oracle late = drive.oracle(k);
    expect_stop(loop.step(drive.measurements(k), &late, drive.reference(k)),
                wc::Status::kStaleInput, "old sample");
    // a gap latches the stop (odometry cannot bridge it) until the loop is reset
    expect_stop(good_steps(1), wc::Status::kStaleInput, "sample after the gap");
    ASSERT_EQ(loop.reset(drive.oracle(k).pose_P, k / kRate), wc::Status::kOk);
    EXPECT_TRUE(wc::is_usable(good_steps(1).status)) << name << " recovers after reset";
  }
}

TEST(EveryLaw, StepWithTheTractionStageCuttingAndGoverningAllocatesNothing) {
  // theta = 100 under the oracle: caps of a fraction of a N m and a reference too fast for the
  // road, so the stage limits every law and the governor slows the reference
  const Drive drive;
  for (const char* name : wc::law_names()) {
    for (const wc::EstimatorKind estimator : {wc::EstimatorKind::kChain, wc::EstimatorKind::kEkf}) {
      wc::LoopConfig c = loop_config(wc::StateSource::kOracle);
      c.estimator = estimator;
      wc::ControlLoop loop;
      ASSERT_EQ(loop.configure(c, name, wc::GainSet{}), wc::Status::kOk) << name;
      ASSERT_TRUE(loop.traction().enabled()) << name;
      ASSERT_EQ(loop.reset(drive.start, 0.0), wc::Status::kOk);
      auto step = [&](int k) {
        wc::Oracle o = drive.oracle(k);
        o.theta = {100.0, 100.0};
        wc::Measurements m = drive.measurements(k);
        m.accel_body_mps2 = {0.0, 0.1, 9.81};
        return loop.step(m, &o, drive.reference(k));
      };
      for (int k = 1; k <= 5; ++k) step(k);
      wheeltwin::testing::AllocationCounter counter;
      for (int k = 6; k <= 400; ++k) {
        EXPECT_TRUE(wc::is_usable(step(k).status)) << name << " step " << k;
      }
      EXPECT_EQ(counter.count(), 0u) << name;
      EXPECT_TRUE(loop.traction().report().governing) << name;
    }
  }
}
