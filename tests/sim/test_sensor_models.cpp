// The chair's sensor models against their statistics and their definitions: Allan
// deviation of a parked chair's gyro and accelerometer against the closed form of the
// configured white noise and bias random walk; encoder speeds quantised to whole counts per
// sample period; rangers that see inside their cone; determinism with the seed; no
// allocation in the step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/contact/native_friction.hpp"
#include "wheeltwin/control/velocity_estimator.hpp"
#include "wheeltwin/run/recorder.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/sim/sensors.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/sim/twin_loop.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace {

namespace scenario = wheeltwin::scenario;
namespace sim = wheeltwin::sim;
namespace model = wheeltwin::model;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

scenario::SensorSpec chair_sensors() {
  scenario::SensorSpec s;
  s.model = scenario::SensorModel::kChair;
  return s;
}

model::ChairModel chair_model(const std::string& extra_world_xml = "") {
  model::PlantChanges c;
  c.extra_world_xml = extra_world_xml;
  return model::load_chair_model(scenario::default_model_path(), c);
}

std::unique_ptr<sim::Simulation> parked(const model::ChairModel& chair,
                                        const scenario::SensorSpec& spec, std::uint64_t seed) {
  auto s = std::make_unique<sim::Simulation>(
      chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair), sim::PhysicsSettings{});
  s->configure_sensors(spec, seed);
  EXPECT_TRUE(s->reset(0.0, 0.0, 0.0).ok);
  return s;
}

// overlapping Allan variance of rate samples y at period T for clusters of m samples
double allan_variance(const std::vector<double>& y, int m) {
  std::vector<double> x(y.size() + 1, 0.0);  // the integral, in units of samples
  for (std::size_t i = 0; i < y.size(); ++i) x[i + 1] = x[i] + y[i];
  const std::size_t n = x.size();
  double sum = 0.0;
  std::size_t terms = 0;
  for (std::size_t j = 0; j + 2 * static_cast<std::size_t>(m) < n; ++j) {
    const double d = x[j + 2 * m] - 2.0 * x[j + m] + x[j];
    sum += d * d;
    ++terms;
  }
  return sum / (2.0 * m * m * static_cast<double>(terms));
}

// the model's Allan variance: white noise N^2 / tau (quantisation as white noise of
// variance lsb^2 / 12 per sample) plus the bias random walk K^2 tau / 3
double model_allan_variance(double N, double K, double lsb, double T, double tau) {
  const double white = N * N + lsb * lsb / 12.0 * T;
  return white / tau + K * K * tau / 3.0;
}

TEST(SensorModels, ParkedChairGyroAndAccelAllanDeviationMatchTheModelWithinTenPercent) {
  const model::ChairModel chair = chair_model();
  const scenario::SensorSpec spec = chair_sensors();
  auto s = parked(chair, spec, 7);
  const double T = s->sensors().imu().period_s();
  const long every = std::lround(T / chair.model->opt.timestep);
  // one distinct AHRS sample per period, as read by the controller, for 600 s
  const long n = std::lround(600.0 / T);
  std::vector<double> gyro[3], accel[3];
  for (auto* v : {gyro, accel})
    for (int k = 0; k < 3; ++k) v[k].reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    for (long j = 0; j < every; ++j) ASSERT_TRUE(s->step(0.0, 0.0, false).ok);
    const wheeltwin::control::Measurements meas = s->measurements(s->time_s());
    for (int k = 0; k < 3; ++k) {
      gyro[k].push_back(meas.gyro_body_radps[k]);
      accel[k].push_back(meas.accel_body_mps2[k]);
    }
  }
  for (const double tau : {0.1, 1.0, 10.0}) {
    const int m = static_cast<int>(std::lround(tau / T));
    double g = 0.0, a = 0.0;  // pooled over the three axes
    for (int k = 0; k < 3; ++k) {
      g += allan_variance(gyro[k], m) / 3.0;
      a += allan_variance(accel[k], m) / 3.0;
    }
    const double g_model =
        model_allan_variance(spec.gyro.noise_density_radps_per_rthz,
                             spec.gyro.bias_walk_radps_per_rts, spec.gyro.resolution_radps, T, tau);
    const double a_model =
        model_allan_variance(spec.accel.noise_density_mps2_per_rthz,
                             spec.accel.bias_walk_mps2_per_rts, spec.accel.resolution_mps2, T, tau);
    std::printf(
        "tau %5.1f s: gyro ADEV %.4e (model %.4e) rad/s, accel ADEV %.4e (model %.4e) m/s^2\n", tau,
        std::sqrt(g), std::sqrt(g_model), std::sqrt(a), std::sqrt(a_model));
    EXPECT_WITHIN(std::sqrt(g), std::sqrt(g_model), relative(0.10)) << "gyro, tau " << tau;
    EXPECT_WITHIN(std::sqrt(a), std::sqrt(a_model), relative(0.10)) << "accel, tau " << tau;
  }
}

TEST(SensorModels, EncoderSpeedIsAWholeNumberOfCountsPerSamplePeriod) {
  const model::ChairModel chair = chair_model();
  auto s = parked(chair, chair_sensors(), 3);
  const sim::EncoderModel& enc = s->sensors().encoders();
  // 500 ppr x4 on the motor shaft through the 32:1 gearbox
  EXPECT_WITHIN(enc.rad_per_count(), 2.0 * std::numbers::pi / (500.0 * 4.0 * 32.0),
                relative(1e-12));
  const long every = std::lround(enc.period_s() / chair.model->opt.timestep);
  const int right = chair.ids.wheel_qpos[0], left = chair.ids.wheel_qpos[1];
  const double q0[2] = {s->data()->qpos[right], s->data()->qpos[left]};
  double prev_angle[2] = {0.0, 0.0}, prev_true[2] = {q0[0], q0[1]};
  int moving = 0;
  for (int k = 0; k < 400; ++k) {
    const double tau = k < 200 ? 8.0 : -3.0;  // accelerate, then brake
    for (long j = 0; j < every; ++j) ASSERT_TRUE(s->step(tau, 0.8 * tau).ok);
    const wheeltwin::control::Measurements meas = s->measurements(s->time_s());
    for (int i = 0; i < 2; ++i) {
      const double counts = meas.wheel_speed_radps[i] * enc.period_s() / enc.rad_per_count();
      EXPECT_WITHIN(counts, std::round(counts), absolute(1e-6)) << "period " << k;
      // the count difference of the period, exactly
      EXPECT_WITHIN(meas.wheel_angle_rad[i] - prev_angle[i],
                    meas.wheel_speed_radps[i] * enc.period_s(), absolute(1e-12));
      // within one count per period of the true mean speed over it
      const double q = s->data()->qpos[i == 0 ? right : left];
      const double true_mean = (q - prev_true[i]) / enc.period_s();
      EXPECT_LT(std::abs(meas.wheel_speed_radps[i] - true_mean),
                enc.rad_per_count() / enc.period_s() + 1e-12);
      // the angle since power-up, to one count
      EXPECT_LT(std::abs(meas.wheel_angle_rad[i] - (q - q0[i])), enc.rad_per_count() + 1e-12);
      if (std::abs(counts) > 5.0) ++moving;
      prev_angle[i] = meas.wheel_angle_rad[i];
      prev_true[i] = q;
    }
  }
  EXPECT_GT(moving, 400);  // the wheels turned many counts per period for most of it
}

TEST(SensorModels, SameSeedGivesBitIdenticalReadingsOnAnyThreadAndAnotherSeedDiffers) {
  const model::ChairModel chair = chair_model();
  const auto record = [&chair](std::uint64_t seed, std::vector<double>* out) {
    auto s = parked(chair, chair_sensors(), seed);
    for (int k = 0; k < 300; ++k) {
      for (int j = 0; j < 5; ++j) s->step(6.0, 4.0);
      const wheeltwin::control::Measurements m = s->measurements(s->time_s());
      for (const double v : {m.wheel_angle_rad[0], m.wheel_speed_radps[1], m.gyro_body_radps[2],
                             m.accel_body_mps2[0], m.rpy_rad[0], m.rpy_rad[2], m.range_m[1],
                             s->sensors().motor_temperature_C(0, 25.0, s->time_s())})
        out->push_back(v);
    }
  };
  std::vector<double> a, b, c, d;
  record(11, &a);
  std::thread t1([&] { record(11, &b); });
  std::thread t2([&] { record(12, &c); });
  t1.join();
  t2.join();
  record(11, &d);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, d);
  EXPECT_NE(a, c);
}

TEST(SensorModels, IdealModelReadsMuJoCosSensordataAsItIs) {
  const model::ChairModel chair = chair_model();
  scenario::SensorSpec ideal;
  ideal.model = scenario::SensorModel::kIdeal;
  auto s = parked(chair, ideal, 5);
  for (int j = 0; j < 50; ++j) s->step(5.0, 3.0);
  const auto a = s->measurements(s->time_s());
  const auto b = sim::read_measurements(chair.model.get(), s->data(), chair.ids, s->time_s(),
                                        s->start_heading_rad());
  EXPECT_EQ(a.wheel_angle_rad, b.wheel_angle_rad);
  EXPECT_EQ(a.gyro_body_radps, b.gyro_body_radps);
  EXPECT_EQ(a.rpy_rad, b.rpy_rad);
  EXPECT_EQ(a.range_m, b.range_m);
  EXPECT_EQ(s->sensors().motor_temperature_C(1, 31.25, 1.0), 31.25);
}

TEST(SensorModels, AccelerometerAtRestOnASlopeReadsMinusGSinPitchAndTheChainRemovesIt) {
  // the chassis held still at a pitch (about its y axis, left; positive nose down): MuJoCo's
  // accelerometer gives the specific force of rest, -g sin(pitch) forward, and the AHRS
  // reports that pitch; the chain calibrated on the flat must then see no acceleration
  const model::ChairModel chair = chair_model();
  const mjModel* m = chair.model.get();
  scenario::SensorSpec ideal;
  ideal.model = scenario::SensorModel::kIdeal;
  auto s = parked(chair, ideal, 3);
  mjData* d = s->data();
  const double g = -m->opt.gravity[2];
  const auto at_rest = [&](double pitch) {
    mjtNum* q = d->qpos + chair.ids.root_qpos;
    q[3] = std::cos(0.5 * pitch);
    q[4] = 0.0;
    q[5] = std::sin(0.5 * pitch);
    q[6] = 0.0;
    mju_zero(d->qvel, m->nv);
    mj_forward(m, d);
    mju_zero(d->qacc, m->nv);  // held: no acceleration
    mj_rnePostConstraint(m, d);
    mj_sensorAcc(m, d);
    return sim::read_measurements(m, d, chair.ids, 0.0, s->start_heading_rad());
  };
  wheeltwin::control::VelocityEstimatorConfig cfg;
  cfg.encoder_gain_per_s = 0.0;  // the accelerometer alone
  cfg.dead_band_mps2 = 0.0;
  wheeltwin::control::VelocityEstimator chain;
  ASSERT_EQ(chain.configure(cfg), wheeltwin::control::Status::kOk);
  const auto flat = at_rest(0.0);
  for (int k = 0; k < cfg.offset_samples; ++k) chain.update(flat, 0.17);
  for (const double pitch : {0.1, -0.1}) {
    const auto meas = at_rest(pitch);
    EXPECT_WITHIN(meas.rpy_rad.y(), pitch, absolute(1e-9));
    EXPECT_WITHIN(meas.accel_body_mps2.x(), -g * std::sin(pitch), absolute(1e-6));
    EXPECT_WITHIN(meas.accel_body_mps2.z(), g * std::cos(pitch), absolute(1e-6));
    // 2 s on the slope: the filter settles on the compensated acceleration, 0 (a wrong sign
    // would leave 2 g sin(0.1) = 1.96 m/s^2)
    for (int k = 0; k < 400; ++k) chain.update(meas, 0.17);
    EXPECT_WITHIN(chain.estimate().a_body_mps2, 0.0, absolute(1e-3)) << "pitch " << pitch;
  }
}

TEST(SensorModels, AhrsRollAndPitchOnAUniformSlopeAreRelativeToGravity) {
  // a uniform road slope tilts gravity and leaves the chassis level in the world: the AHRS,
  // ideal or the chair's, must read the tilt against gravity, the slope itself (against the
  // same chair's reading on the flat: its own tilt on tyres and casters cancels)
  const model::ChairModel flat_chair = chair_model();
  const double slope = 6.0 * std::numbers::pi / 180.0;
  const auto parked_reading = [&](double slope_rad, double uphill_heading_rad,
                                  const scenario::SensorSpec& spec) {
    scenario::RoadSpec road;
    road.slope_rad = slope_rad;
    road.slope_heading_rad = uphill_heading_rad;
    const model::ChairModel chair = wheeltwin::contact::prepare_chair(flat_chair, road);
    auto s = parked(chair, spec, 5);  // settled on its tyres and casters
    return s->measurements(0.0);
  };
  scenario::SensorSpec ideal;
  ideal.model = scenario::SensorModel::kIdeal;
  // the chair's AHRS without its attitude offset and noise, so that the angle shows alone
  scenario::SensorSpec chair = chair_sensors();
  chair.ahrs.attitude_bias_sigma_rad = 0.0;
  chair.ahrs.attitude_noise_rad = 0.0;
  chair.ahrs.misalignment_sigma_rad = 0.0;
  for (const auto& spec : {ideal, chair}) {
    const auto flat = parked_reading(0.0, 0.0, spec);
    // facing uphill: nose up, pitch -slope (positive nose down); uphill to the left: the
    // left side up, roll +slope; the load moving onto the downhill tyre tilts a few mrad more
    const auto up = parked_reading(slope, 0.0, spec);
    const auto left = parked_reading(slope, 0.5 * std::numbers::pi, spec);
    EXPECT_WITHIN(up.rpy_rad.y() - flat.rpy_rad.y(), -slope, absolute(0.005))
        << wheeltwin::input::to_string(spec.model);
    EXPECT_WITHIN(up.rpy_rad.x() - flat.rpy_rad.x(), 0.0, absolute(0.005))
        << wheeltwin::input::to_string(spec.model);
    EXPECT_WITHIN(left.rpy_rad.x() - flat.rpy_rad.x(), slope, absolute(0.01))
        << wheeltwin::input::to_string(spec.model);
    EXPECT_WITHIN(left.rpy_rad.y() - flat.rpy_rad.y(), 0.0, absolute(0.01))
        << wheeltwin::input::to_string(spec.model);
  }
}

TEST(SensorModels, AhrsSampleReachesTheControllerAfterItsLatency) {
  const model::ChairModel chair = chair_model();
  scenario::SensorSpec spec = chair_sensors();
  // a gyro that only quantises, so the delay shows alone
  spec.ahrs.latency_s = 0.02;
  spec.ahrs.misalignment_sigma_rad = 0.0;
  spec.gyro = {0.0, 0.0, 0.0, 0.0, spec.gyro.resolution_radps, spec.gyro.range_radps};
  auto s = parked(chair, spec, 9);
  // spin the chair up; sensordata after step k holds the rates at step k's start
  std::vector<double> ideal_z;
  for (int k = 0; k < 600; ++k) {
    s->step(10.0, -10.0);
    ideal_z.push_back(s->data()->sensordata[chair.ids.imu_gyro + 2]);
  }
  const auto m = s->measurements(s->time_s());
  // t = 0.600 s: the newest sample at least 20 ms old was taken at step 580's start
  const double lsb = spec.gyro.resolution_radps;
  EXPECT_GT(std::abs(ideal_z[599] - ideal_z[580]), 3.0 * lsb);  // the rate changed meanwhile
  EXPECT_WITHIN(m.gyro_body_radps.z(), ideal_z[580], absolute(0.5 * lsb + 1e-12));
}

TEST(SensorModels, AhrsYawDriftsWithoutTheMagnetometerAndStaysBoundedWithIt) {
  const model::ChairModel chair = chair_model();
  scenario::SensorSpec spec = chair_sensors();
  // drift alone: no walk, no noise
  spec.ahrs.yaw_walk_rad_per_rts = 0.0;
  spec.ahrs.attitude_noise_rad = 0.0;
  spec.ahrs.yaw_drift_sigma_radps = 0.01;
  spec.ahrs.mag_time_constant_s = 0.0;
  auto off = parked(chair, spec, 21);
  spec.ahrs.mag_time_constant_s = 5.0;
  auto on = parked(chair, spec, 21);
  const double d = off->sensors().imu().yaw_drift_radps();
  ASSERT_GT(std::abs(d), 1e-3);  // the draw of seed 21 is a real drift
  double off_30 = 0.0;
  for (int k = 1; k <= 60000; ++k) {
    off->step(0.0, 0.0, false);
    on->step(0.0, 0.0, false);
    if (k == 30000) off_30 = off->measurements(off->time_s()).rpy_rad.z();
  }
  const double off_60 = off->measurements(off->time_s()).rpy_rad.z();
  const double on_60 = on->measurements(on->time_s()).rpy_rad.z();
  const double lsb = spec.ahrs.resolution_rad;
  // without the magnetometer the yaw error grows as d t (the parked chair does not turn)
  EXPECT_WITHIN(off_60, d * 60.0, absolute(2.0 * lsb + 1e-4));
  EXPECT_WITHIN(off_30, d * 30.0, absolute(2.0 * lsb + 1e-4));
  // with it the error settles where the pull balances the drift: within d tau + 2 A
  EXPECT_LT(std::abs(on_60), std::abs(d) * 5.0 + 2.0 * spec.ahrs.mag_heading_error_rad + lsb);
  EXPECT_LT(std::abs(on_60), 0.5 * std::abs(off_60));
}

TEST(SensorModels, RangerSeesAPostInsideItsConeThatItsAxisMisses) {
  // a post right of us_1's axis (bearing -10 deg from (0.6, -0.07)), 1.8 m ahead of it
  const std::string post =
      "<geom name=\"post\" type=\"box\" pos=\"2.55 -0.62 0.5\" size=\"0.15 0.15 0.5\" "
      "contype=\"0\" conaffinity=\"0\"/>";
  const model::ChairModel chair = chair_model(post);
  scenario::SensorSpec ideal;
  ideal.model = scenario::SensorModel::kIdeal;
  scenario::SensorSpec spec = chair_sensors();
  spec.ultrasound.dropout_probability = 0.0;
  auto a = parked(chair, ideal, 1);
  auto b = parked(chair, spec, 1);
  for (int j = 0; j < 250; ++j) {
    a->step(0.0, 0.0);
    b->step(0.0, 0.0);
  }
  const auto ra = a->measurements(a->time_s()).range_m;
  const auto rb = b->measurements(b->time_s()).range_m;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(ra[i], 6.0) << "ideal ray of us_" << i;
  // the front face at x = 2.4 m, 1.8 m ahead of the sensor, met by rays up to 20 deg off x
  EXPECT_GE(rb[1], 1.8 - 3 * spec.ultrasound.noise_m);
  EXPECT_LE(rb[1], 1.8 / std::cos(20.0 * std::numbers::pi / 180.0) + 3 * spec.ultrasound.noise_m);
  // the reading is a whole number of the ADC's steps
  EXPECT_WITHIN(rb[1] / spec.ultrasound.resolution_m,
                std::round(rb[1] / spec.ultrasound.resolution_m), absolute(1e-9));
  // the others see nothing (and not the floor)
  EXPECT_EQ(rb[0], 6.0);
  EXPECT_EQ(rb[2], 6.0);
  EXPECT_EQ(rb[3], 6.0);
}

TEST(SensorModels, RangerReadingsChangeOncePerRangingCycle) {
  const std::string wall =
      "<geom name=\"wall\" type=\"box\" pos=\"3.5 0 0.5\" size=\"0.05 2 0.5\" contype=\"0\" "
      "conaffinity=\"0\"/>";
  const model::ChairModel chair = chair_model(wall);
  scenario::SensorSpec spec = chair_sensors();
  spec.ultrasound.dropout_probability = 0.0;
  auto s = parked(chair, spec, 2);
  double last = s->measurements(0.0).range_m[1];
  int changes = 0;
  for (int j = 0; j < 1000; ++j) {
    s->step(0.0, 0.0);
    const double r = s->measurements(s->time_s()).range_m[1];
    if (r != last) ++changes;
    last = r;
  }
  EXPECT_LE(changes, 11);  // 1 s of 99 ms cycles
  EXPECT_GE(changes, 3);   // the noise moves the reading
}

TEST(SensorModels, TemperatureReadingsAreWholeAdcStepsAroundTheTruthPlusTheSensorsOffset) {
  const model::ChairModel chair = chair_model();
  const scenario::SensorSpec spec = chair_sensors();
  auto s = parked(chair, spec, 4);
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double v = s->sensors().motor_temperature_C(0, 40.0, k / spec.temperature.sample_rate_hz);
    EXPECT_WITHIN(v / spec.temperature.resolution_C, std::round(v / spec.temperature.resolution_C),
                  absolute(1e-9));
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // the offset is 0.5 deg C (1 sigma) per sensor: the mean lies within 4 sigma of 40
  EXPECT_WITHIN(mean, 40.0, absolute(4.0 * spec.temperature.offset_sigma_C));
  // noise 0.1 with an LSB of 0.488: the spread lies between the noise and noise + LSB/sqrt(12)
  EXPECT_LE(sd, spec.temperature.noise_C + spec.temperature.resolution_C / std::sqrt(12.0) + 0.05);
  // repeated reads in one ADC period agree
  EXPECT_EQ(s->sensors().motor_temperature_C(1, 40.0, 0.5),
            s->sensors().motor_temperature_C(1, 40.0, 0.5));
}

TEST(SensorModels, TwinStepWithTheChairSensorsAllocatesNothingAfterSetUp) {
  scenario::Scenario s = scenario::load_scenario(
      WHEELTWIN_SOURCE_DIR "/scenarios/dissertation/T4.1_circle_no_slip.yaml");
  s.sensors.model = scenario::SensorModel::kChair;
  const model::ChairModel chair =
      model::load_chair_model(s.model, wheeltwin::run::plant_changes(s));
  sim::Simulation twin(chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair), {});
  twin.configure_sensors(s.sensors, s.seed);
  wheeltwin::control::ControlLoop ctl;
  wheeltwin::control::LoopConfig lc;
  lc.platform = chair.platform;
  ASSERT_EQ(ctl.configure(lc, "kanayama", {}), wheeltwin::control::Status::kOk);
  const auto ref = wheeltwin::run::make_reference(s);
  wheeltwin::run::Recorder rec;
  rec.reserve(2000, chair.model->nq);
  ASSERT_TRUE(twin.reset(1.0, 1.0, 0.0).ok);
  sim::run_twin(twin, ctl, *ref, {0.05, 200.0, 100.0}, rec);
  ASSERT_TRUE(twin.reset(1.0, 1.0, 0.0).ok);
  wheeltwin::testing::AllocationCounter count;
  const auto result = sim::run_twin(twin, ctl, *ref, {1.0, 200.0, 100.0}, rec);
  EXPECT_EQ(count.count(), 0u);
  EXPECT_FALSE(result.diverged);
}

}  // namespace
