// The slip-model EKF: its Kalman core against a hand-written filter, its discretisation and
// Jacobian against closed forms and finite differences, and the estimator on noisy data from
// the library's own six-state slip plant (body speed, yaw rate, theta held or converging,
// consistency, allocations, breakdown).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <random>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/kalman_filter.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/slip_ekf.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;
using wheeltwin::testing::Tolerance;

namespace {

constexpr double kRate = 200.0;
constexpr double kDt = 1.0 / kRate;

// the example chair with its centre of mass at floor height: the reduced plant keeps its
// loads constant, so the EKF must transfer none to model the same plant
wc::PlatformParams flat_platform() {
  wc::PlatformParams p = wc::models::example_platform();
  p.h_cg_m = 1e-6;
  return p;
}

// the EKF's static loads, given to the plant so that both carry the same weight split
Eigen::Vector2d static_loads(const wc::PlatformParams& p) {
  wc::LoadGeometry g;
  EXPECT_EQ(wc::make_load_geometry(p, 0.0, &g), wc::Status::kOk);
  return wc::drive_wheel_loads(g, Eigen::Vector3d(0.0, 0.0, p.g_mps2));
}

// sensor errors added to the plant's ideal readings: white noise and constant biases
struct SensorErrors {
  double encoder_sigma = 0.02, gyro_sigma = 0.01, accel_sigma = 0.1, yaw_sigma = 0.005;
  double gyro_bias = 0.01, accel_bias_x = 0.05, accel_bias_y = -0.03;
};

class NoisySensors {
 public:
  NoisySensors(const SensorErrors& e, unsigned seed) : e_(e), rng_(seed) {}
  wc::Measurements read(const wc::models::PlantSimulator& plant) {
    wc::Measurements m = plant.measurements();
    for (int i = 0; i < 2; ++i) m.wheel_speed_radps[i] += e_.encoder_sigma * n_(rng_);
    m.gyro_body_radps.z() += e_.gyro_bias + e_.gyro_sigma * n_(rng_);
    m.accel_body_mps2.x() += e_.accel_bias_x + e_.accel_sigma * n_(rng_);
    m.accel_body_mps2.y() += e_.accel_bias_y + e_.accel_sigma * n_(rng_);
    m.rpy_rad.z() += e_.yaw_sigma * n_(rng_);
    return m;
  }

 private:
  SensorErrors e_;
  std::mt19937 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

wc::SlipEkfConfig ekf_config(const SensorErrors& e, double theta_prior) {
  wc::SlipEkfConfig c;
  c.encoder_noise_radps = e.encoder_sigma;
  c.gyro_noise_radps = e.gyro_sigma;
  c.accel_noise_mps2 = e.accel_sigma;
  c.yaw_noise_rad = e.yaw_sigma;
  c.imu_latency_s = 0.0;              // the test plant's IMU samples are current
  c.initial_gyro_scale_sigma = 1e-4;  // its gyro has no scale error
  c.theta_prior = theta_prior;
  return c;
}

// errors of one run against the plant's truth
struct EkfRun {
  double v_rms = 0.0, w_rms = 0.0, v_max = 0.0;
  double theta_end = 0.0, theta_sigma_end = 0.0;
  double theta_at_excitation_plus_1s = NAN;  // NaN when the tyres never used half the friction
  bool theta_ever_updated = false;
  double nees_inside_share = 0.0;  // share of samples inside the 95 % interval
  int failures = 0;
};

// runs the EKF alone against the plant for duration_s with the torque law torque(t)
template <typename TorqueFn>
EkfRun run_ekf(const wc::PlatformParams& p, double theta, const Eigen::Vector3d& start,
               const Eigen::Vector2d& eta0, double theta_prior, double duration_s, TorqueFn torque,
               unsigned seed, double score_from_s = 1.0) {
  wc::models::PlantOptions opt;
  opt.kind = wc::models::PlantKind::kSlip;
  opt.theta = Eigen::Vector2d::Constant(theta);
  opt.normal_load_N = static_loads(p);
  wc::models::PlantSimulator plant(p, opt);
  plant.reset(start, eta0);
  const SensorErrors errors;
  NoisySensors sensors(errors, seed);
  wc::SlipEkf ekf;
  EXPECT_EQ(ekf.configure(p, opt.tyre, ekf_config(errors, theta_prior)), wc::Status::kOk);
  EkfRun r;
  double sv = 0.0, sw = 0.0, excited_at = NAN;
  int n = 0, inside = 0;
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();
  const int steps = static_cast<int>(std::lround(duration_s * kRate));
  for (int k = 0; k <= steps; ++k) {
    const wc::Measurements m = sensors.read(plant);
    if (ekf.update(m, tau, k == 0 ? 0.0 : kDt, nullptr) != wc::Status::kOk) ++r.failures;
    const wc::SlipEkfEstimate& e = ekf.estimate();
    r.theta_ever_updated = r.theta_ever_updated || e.theta_updated;
    const Eigen::Vector2d truth = plant.eta();
    const double t = plant.t_s();
    // excitation: the plant's tyre uses more than half of the road's friction
    const wc::models::SlipModel::State xs = plant.slip_state();
    const Eigen::Vector2d vs = plant.slip_model().slip_speed(xs);
    for (int i = 0; i < 2; ++i) {
      const double use =
          opt.tyre.sigma0_per_m * std::abs(xs[4 + i]) * theta / wc::lugre::g(opt.tyre, vs[i]);
      if (std::isnan(excited_at) && use > 0.5) excited_at = t;
    }
    if (!std::isnan(excited_at) && std::isnan(r.theta_at_excitation_plus_1s) &&
        t >= excited_at + 1.0) {
      r.theta_at_excitation_plus_1s = e.theta;
    }
    if (t >= score_from_s) {
      const double ev = e.v_mps - truth.x(), ew = e.w_radps - truth.y();
      sv += ev * ev;
      sw += ew * ew;
      r.v_max = std::max(r.v_max, std::abs(ev));
      // NEES of the observable body speeds [v, w] against the 95 % chi-square(2) bound
      Eigen::Matrix2d Pvw;
      Pvw << ekf.P()(wc::SlipEkf::kSpeed, wc::SlipEkf::kSpeed),
          ekf.P()(wc::SlipEkf::kSpeed, wc::SlipEkf::kYawRate),
          ekf.P()(wc::SlipEkf::kYawRate, wc::SlipEkf::kSpeed),
          ekf.P()(wc::SlipEkf::kYawRate, wc::SlipEkf::kYawRate);
      const Eigen::Vector2d err(ev, ew);
      const double nees = err.dot(Pvw.inverse() * err);
      if (nees <= 5.991) ++inside;
      ++n;
    }
    tau = torque(t, plant);
    plant.advance(tau, kDt);
  }
  r.v_rms = std::sqrt(sv / n);
  r.w_rms = std::sqrt(sw / n);
  r.theta_end = ekf.estimate().theta;
  r.theta_sigma_end = std::sqrt(ekf.estimate().theta_var);
  r.nees_inside_share = static_cast<double>(inside) / n;
  return r;
}

// a wheel-speed servo holding body speeds eta_ref on the plant (what a law would do)
Eigen::Vector2d servo(const wc::PlatformParams& p, const wc::models::PlantSimulator& plant,
                      const Eigen::Vector2d& eta_ref) {
  const Eigen::Vector2d tau =
      20.0 * (wc::wheel_speeds_radps(p, eta_ref) - plant.wheel_speed_radps());
  return tau.cwiseMax(-40.0).cwiseMin(40.0);
}

}  // namespace

TEST(KalmanFilter, MatchesAHandWrittenKalmanFilterOnAConstantVelocityModel) {
  // position-velocity model, position measured: every matrix product written out by hand
  const double dt = 0.01, q = 0.3, r = 0.05;
  Eigen::Matrix2d Phi;
  Phi << 1.0, dt, 0.0, 1.0;
  Eigen::Matrix2d Qd;
  Qd << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt;
  Eigen::Matrix<double, 1, 2> H(1.0, 0.0);
  Eigen::Matrix<double, 1, 1> R;
  R << r * r;
  wc::KalmanFilter<2, 1> kf;
  kf.reset(Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.5, 2.0).asDiagonal());

  double x0 = 0.0, x1 = 1.0, p00 = 0.5, p01 = 0.0, p11 = 2.0;
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 1; k <= 500; ++k) {
    // predict: x = Phi x, P = Phi P Phi' + Qd
    x0 += dt * x1;
    const double a00 = p00 + 2.0 * dt * p01 + dt * dt * p11 + Qd(0, 0);
    const double a01 = p01 + dt * p11 + Qd(0, 1);
    const double a11 = p11 + Qd(1, 1);
    p00 = a00, p01 = a01, p11 = a11;
    kf.predict(Phi * kf.x(), Phi, Qd);
    // update with y = 0.7 t + noise: K = P H' / (H P H' + R), P = (I - K H) P
    const double y = 0.7 * k * dt + r * n(rng);
    const double s = p00 + r * r;
    const double k0 = p00 / s, k1 = p01 / s;
    const double nu = y - x0;
    x0 += k0 * nu;
    x1 += k1 * nu;
    const double b00 = (1.0 - k0) * p00, b01 = (1.0 - k0) * p01, b11 = p11 - k1 * p01;
    p00 = b00, p01 = b01, p11 = b11;
    Eigen::Matrix<double, 1, 1> innovation;
    innovation << y - kf.x().x();
    ASSERT_TRUE(kf.update(innovation, H, R));
    ASSERT_WITHIN(kf.x().x(), x0, absolute(1e-9));
    ASSERT_WITHIN(kf.x().y(), x1, absolute(1e-9));
    ASSERT_WITHIN(kf.P()(0, 0), p00, absolute(1e-9));
    ASSERT_WITHIN(kf.P()(0, 1), p01, absolute(1e-9));
    ASSERT_WITHIN(kf.P()(1, 0), p01, absolute(1e-9));
    ASSERT_WITHIN(kf.P()(1, 1), p11, absolute(1e-9));
    EXPECT_WITHIN(kf.nis(), nu * nu / s, Tolerance{1e-9, 1e-9});
  }
}

TEST(KalmanFilter, MaskedStateKeepsItsValueAndAConsistentCovariance) {
  // the velocity's gain is zeroed: Joseph form with K = [k0, 0], written out by hand
  wc::KalmanFilter<2, 1> kf;
  Eigen::Matrix2d P0;
  P0 << 0.4, 0.1, 0.1, 0.3;
  kf.reset(Eigen::Vector2d(1.0, 2.0), P0);
  Eigen::Matrix<double, 1, 2> H(1.0, 0.0);
  Eigen::Matrix<double, 1, 1> R, nu;
  R << 0.04;
  nu << 0.5;
  ASSERT_TRUE(kf.update(nu, H, R, Eigen::Vector2d(1.0, 0.0)));
  const double k0 = 0.4 / (0.4 + 0.04);
  EXPECT_WITHIN(kf.x().x(), 1.0 + k0 * 0.5, absolute(1e-12));
  EXPECT_WITHIN(kf.x().y(), 2.0, absolute(0.0));
  EXPECT_WITHIN(kf.P()(0, 0), (1 - k0) * (1 - k0) * 0.4 + k0 * k0 * 0.04, absolute(1e-12));
  EXPECT_WITHIN(kf.P()(0, 1), (1 - k0) * 0.1, absolute(1e-12));
  EXPECT_WITHIN(kf.P()(1, 1), 0.3, absolute(1e-12));
}

TEST(MatrixExponential, MatchesClosedFormsOfARotationAndAStiffDecay) {
  // e^([[0, a], [-a, 0]]) is a rotation by a; e^(diag(-900 dt, -3 dt)) the two decays
  const double a = 2.7;
  Eigen::Matrix2d A;
  A << 0.0, a, -a, 0.0;
  const Eigen::Matrix2d E = wc::matrix_exponential<2>(A);
  EXPECT_WITHIN(E(0, 0), std::cos(a), absolute(1e-12));
  EXPECT_WITHIN(E(0, 1), std::sin(a), absolute(1e-12));
  EXPECT_WITHIN(E(1, 0), -std::sin(a), absolute(1e-12));
  EXPECT_WITHIN(E(1, 1), std::cos(a), absolute(1e-12));
  // augmented [[-k, f], [0, 0]]: the exponential-Euler step f (1 - e^-k) / k of x' = -k x + f
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  B(0, 0) = -900.0 * 0.005;
  B(1, 1) = -3.0 * 0.005;
  B(0, 2) = 2.0 * 0.005;
  const Eigen::Matrix3d F = wc::matrix_exponential<3>(B);
  EXPECT_WITHIN(F(0, 0), std::exp(-4.5), relative(1e-12));
  EXPECT_WITHIN(F(1, 1), std::exp(-0.015), relative(1e-12));
  EXPECT_WITHIN(F(0, 2), 2.0 * (1.0 - std::exp(-4.5)) / 900.0, relative(1e-12));
}

TEST(SlipEkf, JacobianMatchesCentralDifferencesOfTheSlipModel) {
  const wc::PlatformParams p = wc::models::example_platform();
  wc::SlipEkf ekf;
  ASSERT_EQ(ekf.configure(p, wc::models::example_tyre(), wc::SlipEkfConfig{}), wc::Status::kOk);
  // right wheel sliding forward, left gripping, on theta 2.2 with disturbances
  wc::SlipEkf::StateVector x;
  x << 9.0, 5.5, 0.4, 1.1, 0.004, -0.0015, 0.3, 0.01, 0.05, -0.02, 0.2, -0.1, 2.2;
  const Eigen::Vector2d tau(25.0, -8.0), loads(560.0, 480.0);
  wc::SlipEkf::StateVector f0;
  wc::SlipEkf::StateMatrix A;
  ekf.dynamics(x, tau, loads, &f0, &A);
  for (int j = 0; j < wc::SlipEkf::kN; ++j) {
    const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
    wc::SlipEkf::StateVector xp = x, xm = x, fp, fm;
    xp[j] += h;
    xm[j] -= h;
    wc::SlipEkf::StateMatrix unused;
    ekf.dynamics(xp, tau, loads, &fp, &unused);
    ekf.dynamics(xm, tau, loads, &fm, &unused);
    const wc::SlipEkf::StateVector col = (fp - fm) / (2.0 * h);
    for (int i = 0; i < wc::SlipEkf::kN; ++i) {
      EXPECT_WITHIN(A(i, j), col[i], Tolerance{1e-5, 1e-6}) << "d f" << i << " / d x" << j;
    }
  }
  // the slip model's own rates in the first six rows
  wc::models::SlipModel model(p, wc::models::example_tyre(), loads);
  const wc::models::SlipModel::State xd =
      model.xdot(x.head<6>(), tau, Eigen::Vector2d::Constant(2.2));
  EXPECT_WITHIN(f0[wc::SlipEkf::kWheelR], xd[0], relative(1e-12));
  EXPECT_WITHIN(f0[wc::SlipEkf::kSpeed], xd[3] + 0.2, relative(1e-12));
  EXPECT_WITHIN(f0[wc::SlipEkf::kYawRate], xd[2] - 0.1, relative(1e-12));
}

TEST(SlipEkf, TracksBodySpeedAndYawRateOfTheNoisySlipPlantOnACircle) {
  const wc::PlatformParams p = flat_platform();
  // theta 2: a 0.8 m/s, 0.4 rad/s circle held by wheel-speed servos, after a ramp from rest
  auto torque = [&p](double t, const wc::models::PlantSimulator& plant) {
    const double k = std::min(1.0, t / 2.0);
    return servo(p, plant, Eigen::Vector2d(0.8 * k, 0.4 * k));
  };
  const EkfRun r =
      run_ekf(p, 2.0, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), 2.0, 10.0, torque, 21);
  std::printf("circle: v rms %.4f max %.4f m/s, w rms %.4f rad/s, NEES inside %.3f\n", r.v_rms,
              r.v_max, r.w_rms, r.nees_inside_share);
  EXPECT_EQ(r.failures, 0);
  EXPECT_LT(r.v_rms, 0.01);
  EXPECT_LT(r.v_max, 0.04);
  EXPECT_LT(r.w_rms, 0.01);
}

TEST(SlipEkf, ThetaHoldsItsPriorWhenTheTyresAreNotExcited) {
  const wc::PlatformParams p = flat_platform();
  // straight at 0.6 m/s on theta 2 with prior 1: the tyres use a few percent of the friction
  auto torque = [&p](double t, const wc::models::PlantSimulator& plant) {
    return servo(p, plant, Eigen::Vector2d(0.6 * std::min(1.0, t / 2.0), 0.0));
  };
  const EkfRun r =
      run_ekf(p, 2.0, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), 1.0, 10.0, torque, 22);
  std::printf("unexcited: theta %.4f sigma %.4f\n", r.theta_end, r.theta_sigma_end);
  EXPECT_WITHIN(r.theta_end, 1.0, absolute(1e-12));
  // it says so: the variance stays at the prior's
  EXPECT_WITHIN(r.theta_sigma_end, wc::SlipEkfConfig{}.theta_prior_sigma, relative(0.05));
  EXPECT_TRUE(std::isnan(r.theta_at_excitation_plus_1s));
  EXPECT_FALSE(r.theta_ever_updated);
}

TEST(SlipEkf, ThetaConvergesWhenTheTyresAreAskedForMoreThanTheRoadGives) {
  const wc::PlatformParams p = flat_platform();
  // theta 2.5 (ice-like) and prior 1: a 40 N m step per wheel at 1 s asks for 235 N per tyre,
  // the road gives 0.9 / 2.5 of the 533 N load, 192 N: the wheels spin up
  auto torque = [](double t, const wc::models::PlantSimulator&) {
    return Eigen::Vector2d::Constant(t >= 1.0 && t < 3.0 ? 40.0 : 0.0);
  };
  const EkfRun r =
      run_ekf(p, 2.5, Eigen::Vector3d::Zero(), Eigen::Vector2d(0.5, 0.0), 1.0, 3.0, torque, 23);
  std::printf("excited: theta 1 s after excitation %.4f, end %.4f sigma %.4f\n",
              r.theta_at_excitation_plus_1s, r.theta_end, r.theta_sigma_end);
  EXPECT_WITHIN(r.theta_at_excitation_plus_1s, 2.5, relative(0.25));
  EXPECT_WITHIN(r.theta_end, 2.5, relative(0.1));
  EXPECT_LT(r.theta_sigma_end, 0.25);
}

TEST(SlipEkf, ThetaSaysItIsUnknownWhenASteadyDemandBelowTheLimitLeavesNoSlip) {
  const wc::PlatformParams p = flat_platform();
  // 25 N m on theta 2.5 asks for 77 % of the friction: LuGre's slip decays to zero while the
  // bristles carry the force, so the data hold no theta and its variance must stay near prior
  auto torque = [](double t, const wc::models::PlantSimulator&) {
    return Eigen::Vector2d::Constant(t >= 1.0 && t < 3.0 ? 25.0 : 0.0);
  };
  const EkfRun r =
      run_ekf(p, 2.5, Eigen::Vector3d::Zero(), Eigen::Vector2d(0.5, 0.0), 1.0, 3.0, torque, 24);
  std::printf("steady demand: theta %.4f sigma %.4f\n", r.theta_end, r.theta_sigma_end);
  EXPECT_GT(r.theta_sigma_end, 0.8 * wc::SlipEkfConfig{}.theta_prior_sigma);
  // and the estimate stays within its own 2 sigma of the truth
  EXPECT_WITHIN(r.theta_end, 2.5, absolute(2.0 * r.theta_sigma_end));
}

TEST(SlipEkf, BodySpeedErrorIsConsistentWithItsCovariance) {
  // NEES of [v, w] over five seeds of the circle: inside the 95 % chi-square(2) interval
  // bound (5.99) for at least 90 % of the samples
  const wc::PlatformParams p = flat_platform();
  auto torque = [&p](double t, const wc::models::PlantSimulator& plant) {
    const double k = std::min(1.0, t / 2.0);
    return servo(p, plant, Eigen::Vector2d(0.8 * k, -0.4 * k));
  };
  for (unsigned seed = 31; seed < 36; ++seed) {
    const EkfRun r =
        run_ekf(p, 1.5, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), 1.5, 6.0, torque, seed);
    std::printf("seed %u: NEES inside %.3f\n", seed, r.nees_inside_share);
    EXPECT_GE(r.nees_inside_share, 0.9) << "seed " << seed;
  }
}

TEST(SlipEkf, ControlLoopStepWithTheEkfAllocatesNothing) {
  const wc::PlatformParams p = wc::models::example_platform();
  for (const char* name : wc::law_names()) {
    for (const wc::StateSource source : {wc::StateSource::kEstimated, wc::StateSource::kOracle}) {
      wc::LoopConfig cfg;
      cfg.platform = p;
      cfg.state_source = source;
      cfg.estimator = wc::EstimatorKind::kEkf;
      // the test plant's IMU samples are current (the default assumes the UM6's 7 ms: with
      // that mismatch kanayama's start-up torque steps break the filter once, a safe stop)
      cfg.ekf.imu_latency_s = 0.0;
      wc::ControlLoop loop;
      ASSERT_EQ(loop.configure(cfg, name, wc::GainSet{}), wc::Status::kOk) << name;
      ASSERT_NE(loop.ekf(), nullptr);
      wc::models::PlantOptions opt;
      opt.kind = wc::models::PlantKind::kSlip;
      wc::models::PlantSimulator plant(p, opt);
      plant.reset(Eigen::Vector3d(0.0, -0.1, 0.0));
      ASSERT_EQ(loop.reset(Eigen::Vector3d(0.0, -0.1, 0.0), 0.0), wc::Status::kOk);
      const wc::ConstantSpeedTrajectory circle(Eigen::Vector3d::Zero(), 0.5, 0.3);
      auto period = [&] {
        const wc::Measurements m = plant.measurements();
        const wc::Oracle o = plant.oracle();
        const wc::Command c = loop.step(m, &o, circle.at(plant.t_s()));
        plant.advance(c.torque_Nm, kDt);
        return c;
      };
      for (int k = 0; k < 5; ++k) period();
      wheeltwin::testing::AllocationCounter counter;
      // statuses are checked after the count: a failed expectation's message allocates
      wc::Status worst = wc::Status::kOk;
      int worst_k = -1;
      for (int k = 0; k < 300; ++k) {
        const wc::Command c = period();
        if (!wc::is_usable(c.status) && worst_k < 0) {
          worst = c.status;
          worst_k = k;
        }
      }
      const std::size_t allocations = counter.count();
      EXPECT_EQ(allocations, 0u) << name;
      EXPECT_LT(worst_k, 0) << name << " "
                            << (source == wc::StateSource::kOracle ? "oracle" : "estimated") << ": "
                            << wc::to_string(worst) << " at period " << worst_k;
    }
  }
}

TEST(SlipEkf, FilterBreakdownStopsTheLoopWithZeroTorqueAndRestarts) {
  const wc::PlatformParams p = wc::models::example_platform();
  wc::LoopConfig cfg;
  cfg.platform = p;
  cfg.estimator = wc::EstimatorKind::kEkf;
  wc::ControlLoop loop;
  ASSERT_EQ(loop.configure(cfg, "backstepping_slip", wc::GainSet{}), wc::Status::kOk);
  ASSERT_EQ(loop.reset(Eigen::Vector3d::Zero(), 0.0), wc::Status::kOk);
  const wc::ConstantSpeedTrajectory circle(Eigen::Vector3d::Zero(), 0.5, 0.3);
  wc::Measurements m;
  m.accel_body_mps2.z() = 9.81;
  for (int k = 1; k <= 10; ++k) {
    m.t_s = k * kDt;
    EXPECT_TRUE(wc::is_usable(loop.step(m, nullptr, circle.at(m.t_s)).status));
  }
  // a finite but absurd encoder reading overflows the covariance
  m.t_s += kDt;
  m.wheel_speed_radps = Eigen::Vector2d::Constant(1e300);
  const wc::Command c = loop.step(m, nullptr, circle.at(m.t_s));
  EXPECT_EQ(c.status, wc::Status::kNumericalFailure);
  EXPECT_WITHIN(c.torque_Nm.norm(), 0.0, absolute(0.0));
  // the filter starts again from the next sane measurement
  m.wheel_speed_radps.setZero();
  m.t_s += kDt;
  const wc::Command again = loop.step(m, nullptr, circle.at(m.t_s));
  EXPECT_TRUE(wc::is_usable(again.status)) << wc::to_string(again.status);
  EXPECT_TRUE(again.torque_Nm.allFinite());
}

TEST(SlipEkf, ConfigurationWithoutLoadGeometryIsRejected) {
  wc::PlatformParams p = wc::models::example_platform();
  p.h_cg_m = 0.0;
  wc::LoopConfig cfg;
  cfg.platform = p;
  cfg.estimator = wc::EstimatorKind::kEkf;
  wc::ControlLoop loop;
  EXPECT_EQ(loop.configure(cfg, "kanayama", wc::GainSet{}), wc::Status::kInvalidParameter);
  wc::SlipEkfConfig bad;
  bad.theta_prior = 50.0;  // above theta_max
  wc::SlipEkf ekf;
  EXPECT_EQ(ekf.configure(wc::models::example_platform(), wc::models::example_tyre(), bad),
            wc::Status::kInvalidParameter);
}
