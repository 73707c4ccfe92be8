// Velocity estimator against synthetic IMU and encoder signals with known truth: sensor
// offsets, a changing pitch, seeded noise, a bias inside the dead band.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wheeltwin/control/velocity_estimator.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;

namespace {

constexpr double kDt = 0.005;
constexpr double kG = 9.81;

// truth: at rest 1.5 s, +0.5 m/s^2 for 2 s, cruise at 1 m/s, -0.5 m/s^2 from 6 s to 8 s
double true_accel(double t) {
  if (t >= 1.5 && t < 3.5) return 0.5;
  if (t >= 6.0 && t < 8.0) return -0.5;
  return 0.0;
}
double true_speed(double t) {
  if (t < 1.5) return 0.0;
  if (t < 3.5) return 0.5 * (t - 1.5);
  if (t < 6.0) return 1.0;
  if (t < 8.0) return 1.0 - 0.5 * (t - 6.0);
  return 0.0;
}
// pitch: 0.05 rad at start, onto a steeper slope between 4 s and 5 s
double true_pitch(double t) {
  if (t < 4.0) return 0.05;
  if (t < 5.0) return 0.05 + 0.07 * (t - 4.0);
  return 0.12;
}

struct SpeedRun {
  double max_err_after_calibration = 0.0;
  double rms_err = 0.0;
  double rms_encoder_err = 0.0;
  double offset = 0.0;
};

// accelerometer: a cos(pitch) - g sin(pitch) + bias + noise (pitch positive nose down, as the
// AHRS reports it); encoder: truth + noise
SpeedRun simulate(wc::VelocityEstimatorConfig cfg, double accel_bias, double accel_noise,
                  double encoder_noise, unsigned seed) {
  wc::VelocityEstimator est;
  EXPECT_EQ(est.configure(cfg), wc::Status::kOk);
  std::mt19937 rng(seed);
  std::normal_distribution<double> na(0.0, accel_noise), ne(0.0, encoder_noise);
  SpeedRun r;
  double sum2 = 0.0, sum2_enc = 0.0;
  int n = 0;
  for (int k = 0; k < 1800; ++k) {
    const double t = k * kDt;
    const double pitch = true_pitch(t);
    const double a_xs =
        true_accel(t) * std::cos(pitch) - kG * std::sin(pitch) + accel_bias + na(rng);
    const double v_enc = true_speed(t) + ne(rng);
    const wc::VelocityEstimate& e = est.update(a_xs, 0.0, pitch, 0.0, 0.0, v_enc);
    if (k >= cfg.offset_samples) {
      const double err = e.v_mps - true_speed(t + kDt);
      r.max_err_after_calibration = std::max(r.max_err_after_calibration, std::abs(err));
      sum2 += err * err;
      sum2_enc += (v_enc - true_speed(t)) * (v_enc - true_speed(t));
      ++n;
    }
  }
  r.rms_err = std::sqrt(sum2 / n);
  r.rms_encoder_err = std::sqrt(sum2_enc / n);
  r.offset = est.accel_offset_mps2();
  return r;
}

}  // namespace

TEST(VelocityEstimator, RemovesOffsetAndGravityWhenIntegratingTheAccelerometerAlone) {
  wc::VelocityEstimatorConfig cfg;
  cfg.encoder_gain_per_s = 0.0;  // pure integration: any offset or gravity error would drift
  const SpeedRun r = simulate(cfg, 0.2, 0.02, 0.0, 11);
  // bias averaged over 200 noisy samples: 0.02/sqrt(200) = 0.0014 standard error
  EXPECT_WITHIN(r.offset, 0.2, absolute(0.006));
  // an uncompensated 0.2 m/s^2 would drift 1.6 m/s in 8 s; pitch 0.12 rad would be 1.2 m/s^2
  EXPECT_LT(r.max_err_after_calibration, 0.06);
}

TEST(VelocityEstimator, FusionWithTheEncoderBeatsTheEncoderNoise) {
  const wc::VelocityEstimatorConfig cfg;  // complementary gain 2/s
  const SpeedRun r = simulate(cfg, 0.2, 0.05, 0.05, 12);
  std::printf("fused rms %.4f m/s, encoder rms %.4f m/s\n", r.rms_err, r.rms_encoder_err);
  EXPECT_LT(r.rms_err, 0.4 * r.rms_encoder_err);
  EXPECT_LT(r.max_err_after_calibration, 0.08);
}

TEST(VelocityEstimator, DeadBandStopsDriftFromASmallResidualBias) {
  // chair at rest; after calibration the bias grows by 0.01 m/s^2 (inside the dead band)
  auto drift = [](double dead_band) {
    wc::VelocityEstimatorConfig cfg;
    cfg.encoder_gain_per_s = 0.0;
    cfg.dead_band_mps2 = dead_band;
    wc::VelocityEstimator est;
    EXPECT_EQ(est.configure(cfg), wc::Status::kOk);
    double v = 0.0;
    for (int k = 0; k < 1200; ++k) {
      const double bias = k < cfg.offset_samples ? 0.0 : 0.01;
      v = est.update(bias, 0.0, 0.0, 0.0, 0.0, 0.0).v_mps;
    }
    return v;
  };
  EXPECT_WITHIN(drift(0.03), 0.0, absolute(1e-12));
  // without the dead band: 0.01 m/s^2 over 5 s (the filter's DC gain is 1)
  EXPECT_WITHIN(drift(0.0), 0.05, absolute(0.002));
}

TEST(VelocityEstimator, YawRateIsDebiasedAndVibrationFiltered) {
  const wc::VelocityEstimatorConfig cfg;
  wc::VelocityEstimator est;
  ASSERT_EQ(est.configure(cfg), wc::Status::kOk);
  std::mt19937 rng(13);
  std::normal_distribution<double> noise(0.0, 0.01);
  double max_err = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * kDt;
    const double truth = t < 1.0 ? 0.0 : 0.5 * std::sin(2.0 * M_PI * 0.5 * (t - 1.0));
    // bias 0.02 rad/s, 70 Hz vibration (in the 20 Hz filter's stop band), white noise
    const double gz = truth + 0.02 + 0.2 * std::sin(2.0 * M_PI * 70.0 * t) + noise(rng);
    const double w = est.update(0.0, 0.0, 0.0, 0.0, gz, 0.0).w_radps;
    if (t > 1.5) max_err = std::max(max_err, std::abs(w - truth));
  }
  EXPECT_WITHIN(est.gyro_offset_radps(), 0.02, absolute(0.004));
  // phase lag of about 10 ms at 0.5 Hz costs 0.016 rad/s; vibration is down 40 dB
  EXPECT_LT(max_err, 0.05);
}

TEST(VelocityEstimator, RejectsFilterRateMismatch) {
  wc::VelocityEstimatorConfig cfg;
  cfg.rate_hz = 100.0;
  wc::VelocityEstimator est;
  EXPECT_EQ(est.configure(cfg), wc::Status::kInvalidParameter);
}
