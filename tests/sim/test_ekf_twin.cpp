// The slip-model EKF in the twin on T5.1 (kanayama on oracle states, the EKF alongside), on
// the ideal sensors (MuJoCo's sensordata) and on the chair sensors, against the ground truth
// and the contact solve's normal loads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/sim/sensors.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/sim/twin_loop.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace {

namespace fs = std::filesystem;
namespace control = wheeltwin::control;
namespace run = wheeltwin::run;
namespace scenario = wheeltwin::scenario;
namespace sim = wheeltwin::sim;
namespace model = wheeltwin::model;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

const fs::path kRoot = WHEELTWIN_SOURCE_DIR;

// estimation errors of the EKF against the truth over a run
struct Errors {
  double v_sum2 = 0.0, w_sum2 = 0.0, v_max = 0.0;
  long n = 0;
  double load_outer_sum = 0.0, load_inner_sum = 0.0, true_outer_sum = 0.0, true_inner_sum = 0.0;
  long n_loads = 0;
};

// the library's ControlLoop on the twin's sensors, recording the EKF's errors after each step
class EkfProbe final : public sim::TwinDriver {
 public:
  // chair: the twin's sensor models (Simulation::measurements), else MuJoCo's sensordata
  EkfProbe(const sim::Simulation& s, control::ControlLoop& loop, double loads_from_s, bool chair)
      : sim_(s), loop_(loop), loads_from_s_(loads_from_s), chair_(chair) {}
  void start(const control::Oracle& truth) noexcept override { loop_.reset(truth.pose_P, 0.0); }
  control::Status control(double t_s, const control::Oracle& truth, const control::Reference& ref,
                          const char**) noexcept override {
    const control::Measurements meas =
        chair_ ? sim_.measurements(t_s)
               : sim::read_measurements(sim_.model(), sim_.data(), sim_.chair().ids, t_s,
                                        sim_.start_heading_rad());
    cmd_ = loop_.step(meas, &truth, ref);
    const control::SlipEkfEstimate& e = loop_.ekf()->estimate();
    record_theta(t_s, truth, e);
    if (t_s >= 1.0) {
      const double ev = e.v_mps - truth.eta.x(), ew = e.w_radps - truth.eta.y();
      err.v_sum2 += ev * ev;
      err.w_sum2 += ew * ew;
      err.v_max = std::max(err.v_max, std::abs(ev));
      ++err.n;
    }
    if (t_s >= loads_from_s_) {
      // the circle turns left: the right wheel is outside
      err.load_outer_sum += e.normal_load_N.x();
      err.load_inner_sum += e.normal_load_N.y();
      err.true_outer_sum += truth.normal_load_N.x();
      err.true_inner_sum += truth.normal_load_N.y();
      ++err.n_loads;
    }
    return cmd_.status;
  }
  Eigen::Vector2d begin_step() noexcept override { return cmd_.torque_Nm; }

  Errors err;
  // theta against the truth: time, estimate, its sigma, the patch's theta under the right
  // tyre, and the largest share of the road's friction a tyre uses, sigma0 |z| theta / h(v_s)
  struct ThetaSample {
    double t_s, theta, sigma, true_theta, true_use;
  };
  std::vector<ThetaSample> theta;

 private:
  void record_theta(double t_s, const control::Oracle& truth, const control::SlipEkfEstimate& e) {
    const control::Measurements exact = sim::read_measurements(
        sim_.model(), sim_.data(), sim_.chair().ids, t_s, sim_.start_heading_rad());
    const control::lugre::Params& tyre = loop_.ekf()->config().tyre;
    const double r = sim_.chair().platform.r_m, R = sim_.chair().platform.R_m;
    double use = 0.0;
    for (int i = 0; i < 2; ++i) {
      const double side = i == 0 ? 1.0 : -1.0;
      const double vs = r * exact.wheel_speed_radps[i] - truth.eta.x() - side * R * truth.eta.y();
      use = std::max(use, tyre.sigma0_per_m * std::abs(truth.bristle_m[i]) * truth.theta[i] /
                              control::lugre::g(tyre, vs));
    }
    theta.push_back({t_s, e.theta, std::sqrt(e.theta_var), truth.theta.x(), use});
  }

  const sim::Simulation& sim_;
  control::ControlLoop& loop_;
  double loads_from_s_;
  bool chair_;
  control::Command cmd_{};
};

class NullSink final : public sim::SampleSink {
 public:
  void record(const sim::Sample&) noexcept override {}
};

}  // namespace

namespace {

// the scenario with the EKF alongside on the ideal or the chair sensors; loads from loads_from_s
struct ProbeRun {
  Errors err;
  std::vector<EkfProbe::ThetaSample> theta;
  bool diverged = false;
};

ProbeRun run_probe(scenario::Scenario s, bool chair, double loads_from_s,
                   double slide_slip_mps = 0.0) {
  ProbeRun out;
  s.controller.estimator = control::EstimatorKind::kEkf;
  s.sensors.model = chair ? scenario::SensorModel::kChair : scenario::SensorModel::kIdeal;
  const model::ChairModel nominal = model::load_chair_model(s.model);
  const model::ChairModel plant = run::load_plant(s);
  EXPECT_GT(nominal.platform.h_cg_m, 0.3);
  EXPECT_GT(nominal.platform.wheelbase_m, 0.3);
  control::ControlLoop loop;
  control::LoopConfig config = run::loop_config(s, plant, nominal.platform);
  config.ekf.slide_slip_mps = slide_slip_mps;
  EXPECT_EQ(loop.configure(config, s.controller.type, control::GainSet{}), control::Status::kOk);
  EXPECT_NE(loop.ekf(), nullptr);
  if (!loop.ekf()) return out;
  sim::Simulation simulation(plant, wheeltwin::contact::make_contact_model(s.road, plant),
                             sim::PhysicsSettings{});
  if (chair) simulation.configure_sensors(s.sensors, s.seed);
  EXPECT_TRUE(
      simulation.reset(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad).ok);
  const auto reference = run::make_reference(s);
  EkfProbe probe(simulation, loop, loads_from_s, chair);
  NullSink sink;
  out.diverged = sim::run_twin(simulation, probe, *reference,
                               sim::TwinSchedule{s.duration_s, s.controller.rate_hz, 100.0}, sink)
                     .diverged;
  out.err = probe.err;
  out.theta = std::move(probe.theta);
  return out;
}

// T5.1 with the EKF alongside on the ideal or the chair sensors: the bounds
void t51_estimates_within_bounds(bool chair) {
  // the filter's sensor settings come from the sensor block: they match the readings below
  const ProbeRun r = run_probe(
      scenario::load_scenario(kRoot / "scenarios/lugre/T5.1_slip_circle_theta2.yaml"), chair, 8.0);
  ASSERT_FALSE(r.diverged);
  const Errors& e = r.err;
  const double v_rms = std::sqrt(e.v_sum2 / e.n), w_rms = std::sqrt(e.w_sum2 / e.n);
  const double outer = e.load_outer_sum / e.n_loads, inner = e.load_inner_sum / e.n_loads;
  const double true_outer = e.true_outer_sum / e.n_loads, true_inner = e.true_inner_sum / e.n_loads;
  std::printf(
      "T5.1 EKF, %s sensors: v rms %.4f max %.4f m/s, w rms %.4f rad/s; loads from 8 s: outer %.0f "
      "(contact %.0f) N, inner %.0f (contact %.0f) N\n",
      chair ? "chair" : "ideal", v_rms, e.v_max, w_rms, outer, true_outer, inner, true_inner);
  EXPECT_LT(v_rms, 0.03);
  EXPECT_LT(e.v_max, 0.08);
  EXPECT_LT(w_rms, 0.02);
  EXPECT_WITHIN(outer, true_outer, relative(0.1));
  EXPECT_WITHIN(inner, true_inner, relative(0.1));
}

}  // namespace

TEST(EkfTwin, T51EstimatesBodySpeedYawRateAndLoadsOfTheTwin) {
  t51_estimates_within_bounds(false);
}

TEST(EkfTwin, T51EstimatesBodySpeedYawRateAndLoadsOnTheChairSensors) {
  t51_estimates_within_bounds(true);
}

namespace {

// the theta acceptance on one run: from the first time a tyre uses more than half the
// friction the road has (the truth), the estimate is within 25 % of the patch's theta by 1 s
// later and stays there while the demand lasts; returns the number of such onsets checked
int theta_found_within_one_second(const ProbeRun& run) {
  int onsets = 0;
  bool demanding = false;
  double onset_s = 0.0;
  for (const auto& x : run.theta) {
    if (!demanding && x.true_use > 0.5) {
      demanding = true;
      onset_s = x.t_s;
      ++onsets;
    }
    if (demanding && x.true_use < 0.5) demanding = false;
    if (demanding && x.t_s >= onset_s + 1.0) {
      EXPECT_WITHIN(x.theta, x.true_theta, relative(0.25))
          << "t " << x.t_s << " s, onset at " << onset_s << " s";
    }
  }
  return onsets;
}

}  // namespace

TEST(EkfTheta, BrakingOnIceFindsThePatchThetaWithinOneSecondOnIdealSensors) {
  // starting and braking harder than the ice allows, the traction stage off: the tyres slide,
  // the slide detector measures theta 5 from its prior 1
  const ProbeRun run = run_probe(
      scenario::load_scenario(kRoot / "scenarios/showcase/braking_on_ice.yaml"), false, 1e9, 0.1);
  ASSERT_FALSE(run.diverged);
  EXPECT_GE(theta_found_within_one_second(run), 2);  // the start and the stop, at least
  EXPECT_WITHIN(run.theta.back().theta, 5.0, relative(0.25));
}

TEST(EkfTheta, DryToIceCrossingNeverAsksForHalfTheFrictionAndThetaHoldsItsPriorOnIdealSensors) {
  // at a constant 1 m/s the ice is crossed with less than half its friction in use: theta has
  // nothing to learn there and must stay within its prior's 2 sigma on the dry floor
  const ProbeRun run =
      run_probe(scenario::load_scenario(kRoot / "scenarios/showcase/dry_to_ice_crossing.yaml"),
                false, 1e9, 0.1);
  ASSERT_FALSE(run.diverged);
  EXPECT_EQ(theta_found_within_one_second(run), 0);
  for (const auto& x : run.theta) {
    if (x.true_theta != 1.0) continue;
    EXPECT_WITHIN(x.theta, 1.0, absolute(2.0 * 1.0)) << "t " << x.t_s;
  }
}
