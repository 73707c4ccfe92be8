// C ABI round trip: create / reset / step / destroy through c_api.h gives bit-identical
// torques and statuses to a ControlLoop driven with the same inputs, for every law.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "wheeltwin/control/c_api.h"
#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;

namespace {

// a C ABI configuration of the example platform at 200 Hz and 60 N m for law
wt_config example_config(const char* law) {
  const wc::PlatformParams p = wc::models::example_platform();
  wt_config cfg{};
  cfg.platform = {p.m_kg, p.m_w_kg, p.I_kgm2, p.I_w_kgm2, p.R_m,
                  p.r_m,  p.d_m,    p.g_mps2, p.h_cg_m,   p.wheelbase_m};
  cfg.rate_hz = 200.0;
  cfg.torque_limit_Nm = 60.0;
  cfg.torque_rate_limit_Nmps = 4000.0;
  cfg.max_input_age_s = 0.05;
  cfg.law = law;
  return cfg;
}

}  // namespace

TEST(CApi, RoundTripMatchesControlLoopForEveryLaw) {
  const wc::PlatformParams p = wc::models::example_platform();
  for (const char* name : wc::law_names()) {
    for (int use_oracle = 0; use_oracle <= 1; ++use_oracle) {
      // one non-default gain travels through the ABI: the law's first
      const wc::TrackingLaw* law_probe = nullptr;
      wc::ControlLoop probe;
      ASSERT_EQ(probe.configure(wc::LoopConfig{p}, name, wc::GainSet{}), wc::Status::kOk);
      law_probe = probe.law();
      // slip laws need bristle states and loads, which only the oracle gives
      if (!use_oracle && law_probe->needs_friction_state()) continue;
      const wc::GainSpec& g0 = law_probe->gain_specs()[0];
      const double g0_value = 0.5 * (g0.default_value + g0.min_value);
      const char* names[] = {g0.name};
      const double values[] = {g0_value};

      wt_config cfg = example_config(name);
      cfg.use_oracle = use_oracle;
      cfg.n_gains = 1;
      cfg.gain_names = names;
      cfg.gain_values = values;
      int status = -100;
      wt_controller* c = wt_controller_create(&cfg, &status);
      ASSERT_NE(c, nullptr) << name << " status " << status;
      ASSERT_EQ(status, 0);

      wc::LoopConfig lc;
      lc.platform = p;
      lc.state_source = use_oracle ? wc::StateSource::kOracle : wc::StateSource::kEstimated;
      wc::GainSet gains;
      gains.set(g0.name, g0_value);
      wc::ControlLoop loop;
      ASSERT_EQ(loop.configure(lc, name, gains), wc::Status::kOk);

      const double start[3] = {0.1, -0.2, 0.3};
      ASSERT_EQ(wt_controller_reset(c, start, 0.0), 0);
      ASSERT_EQ(loop.reset(Eigen::Vector3d(0.1, -0.2, 0.3), 0.0), wc::Status::kOk);

      // a wandering input sequence that exercises every field the loop reads
      for (int k = 1; k <= 300; ++k) {
        const double t = k / 200.0;
        wt_measurements m{};
        m.t_s = t;
        m.wheel_speed_radps[0] = 2.0 + std::sin(t);
        m.wheel_speed_radps[1] = 1.5 + std::cos(1.3 * t);
        m.wheel_angle_rad[0] = 2.0 * t;
        m.wheel_angle_rad[1] = 1.5 * t;
        m.accel_body_mps2[0] = 0.1 * std::sin(3.0 * t);
        m.accel_body_mps2[2] = 9.81;
        m.gyro_body_radps[2] = 0.2 * std::cos(t);
        m.rpy_rad[1] = 0.02;
        m.rpy_rad[2] = 0.1 * t;
        for (double& r : m.range_m) r = 6.0;
        wt_oracle o{{0.1 + 0.4 * t, -0.2 + 0.1 * t, 0.3 + 0.1 * t},
                    {0.4, 0.1},
                    {1e-4, 2e-4},
                    {610.0, 590.0},
                    {1.0, 2.0}};
        wt_reference r{{0.5 * t, 0.0, 0.05 * t}, {0.5, 0.05}, {0.0, 0.0}, {0.0, 0.0}};

        const wt_command got = wt_controller_step(c, &m, &o, &r);

        wc::Measurements cm;
        cm.t_s = m.t_s;
        cm.wheel_speed_radps = {m.wheel_speed_radps[0], m.wheel_speed_radps[1]};
        cm.wheel_angle_rad = {m.wheel_angle_rad[0], m.wheel_angle_rad[1]};
        cm.accel_body_mps2 = {m.accel_body_mps2[0], m.accel_body_mps2[1], m.accel_body_mps2[2]};
        cm.gyro_body_radps = {m.gyro_body_radps[0], m.gyro_body_radps[1], m.gyro_body_radps[2]};
        cm.rpy_rad = {m.rpy_rad[0], m.rpy_rad[1], m.rpy_rad[2]};
        wc::Oracle co;
        co.pose_P = {o.pose_P[0], o.pose_P[1], o.pose_P[2]};
        co.eta = {o.eta[0], o.eta[1]};
        co.bristle_m = {o.bristle_m[0], o.bristle_m[1]};
        co.normal_load_N = {o.normal_load_N[0], o.normal_load_N[1]};
        co.theta = {o.theta[0], o.theta[1]};
        wc::Reference cr;
        cr.pose = {r.pose[0], r.pose[1], r.pose[2]};
        cr.eta = {r.eta[0], r.eta[1]};
        const wc::Command want = loop.step(cm, &co, cr);

        ASSERT_EQ(got.status, static_cast<int>(want.status)) << name << " step " << k;
        EXPECT_WITHIN(got.torque_Nm[0], want.torque_Nm.x(), absolute(0.0));
        EXPECT_WITHIN(got.torque_Nm[1], want.torque_Nm.y(), absolute(0.0));
      }
      wt_controller_destroy(c);
    }
  }
}

TEST(CApi, CreateRejectsUnknownLawAndBadGain) {
  wt_config cfg = example_config("no_such_law");
  int status = 0;
  EXPECT_EQ(wt_controller_create(&cfg, &status), nullptr);
  EXPECT_EQ(status, static_cast<int>(wc::Status::kUnknownLaw));
  cfg.law = wc::law_names()[0];
  const char* names[] = {"k_x"};
  const double values[] = {-1.0};
  cfg.n_gains = 1;
  cfg.gain_names = names;
  cfg.gain_values = values;
  EXPECT_EQ(wt_controller_create(&cfg, &status), nullptr);
  EXPECT_EQ(status, static_cast<int>(wc::Status::kInvalidParameter));
  EXPECT_STREQ(wt_status_string(static_cast<int>(wc::Status::kStaleInput)), "stale_input");
}

TEST(CApi, EkfEstimateMatchesTheControlLoopsEstimate) {
  const wc::PlatformParams p = wc::models::example_platform();
  wt_config cfg = example_config("backstepping_slip");
  cfg.estimator = 1;
  int status = -100;
  wt_controller* c = wt_controller_create(&cfg, &status);
  ASSERT_NE(c, nullptr) << status;
  wc::LoopConfig lc;
  lc.platform = p;
  lc.estimator = wc::EstimatorKind::kEkf;
  wc::ControlLoop loop;
  ASSERT_EQ(loop.configure(lc, "backstepping_slip", wc::GainSet{}), wc::Status::kOk);
  const double start[3] = {0.0, 0.0, 0.0};
  ASSERT_EQ(wt_controller_reset(c, start, 0.0), 0);
  ASSERT_EQ(loop.reset(Eigen::Vector3d::Zero(), 0.0), wc::Status::kOk);
  wt_estimate e{};
  for (int k = 1; k <= 100; ++k) {
    wt_measurements m{};
    m.t_s = k * 0.005;
    m.wheel_speed_radps[0] = 0.02 * k;
    m.wheel_speed_radps[1] = 0.015 * k;
    m.accel_body_mps2[0] = 0.3;
    m.accel_body_mps2[2] = 9.81;
    m.gyro_body_radps[2] = 0.001 * k;
    wt_reference r{};
    r.eta[0] = 0.5;
    const wt_command cmd = wt_controller_step(c, &m, nullptr, &r);
    wc::Measurements cm;
    cm.t_s = m.t_s;
    cm.wheel_speed_radps = {m.wheel_speed_radps[0], m.wheel_speed_radps[1]};
    cm.accel_body_mps2 = {0.3, 0.0, 9.81};
    cm.gyro_body_radps = {0.0, 0.0, m.gyro_body_radps[2]};
    wc::Reference cr;
    cr.eta = {0.5, 0.0};
    const wc::Command ccmd = loop.step(cm, nullptr, cr);
    ASSERT_EQ(cmd.status, static_cast<int>(ccmd.status));
    ASSERT_EQ(wt_controller_estimate(c, &e), 0);
    const wc::SlipEkfEstimate& x = loop.ekf()->estimate();
    EXPECT_WITHIN(e.v_mps, x.v_mps, absolute(0.0));
    EXPECT_WITHIN(e.normal_load_N[1], x.normal_load_N.y(), absolute(0.0));
    EXPECT_WITHIN(e.theta_var, x.theta_var, absolute(0.0));
    EXPECT_WITHIN(e.bristle_var[0], x.bristle_var.x(), absolute(0.0));
  }
  wt_controller_destroy(c);
  // without the EKF there is no estimate to read
  cfg.estimator = 0;
  wt_controller* chain = wt_controller_create(&cfg, &status);
  ASSERT_NE(chain, nullptr);
  EXPECT_EQ(wt_controller_estimate(chain, &e), static_cast<int>(wc::Status::kInvalidParameter));
  wt_controller_destroy(chain);
  cfg.estimator = 7;
  EXPECT_EQ(wt_controller_create(&cfg, &status), nullptr);
  EXPECT_EQ(status, static_cast<int>(wc::Status::kInvalidParameter));
}
