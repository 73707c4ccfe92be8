// Times ControlLoop::step for every law in law_names() on a recorded closed-loop input
// sequence, and prints mean, median, 99th percentile and maximum per step against the 5 us
// budget; then the same with the slip-model EKF (estimator ekf) against its 20 us budget. The
// traction stage (docs/traction.md) is on, as by default; a last block times the EKF rows
// with it off for comparison.
// Usage: bench_controllers [steps per law, default 20000].
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"

namespace wc = wheeltwin::control;

namespace {

constexpr double kBudget_us = 5.0;
constexpr double kEkfBudget_us = 20.0;

struct Sample {
  wc::Measurements m;
  wc::Oracle o;
  wc::Reference r;
};

// inputs: Kanayama on the slip plant following a circle, recorded once
std::vector<Sample> record_inputs(int n) {
  wc::LoopConfig cfg;
  cfg.platform = wc::models::example_platform();
  cfg.state_source = wc::StateSource::kOracle;
  wc::ControlLoop loop;
  loop.configure(cfg, "kanayama", wc::GainSet{});
  wc::models::PlantOptions opt;
  opt.kind = wc::models::PlantKind::kSlip;
  wc::models::PlantSimulator plant(cfg.platform, opt);
  const Eigen::Vector3d start(0.0, -0.2, 0.0);
  plant.reset(start);
  loop.reset(start, 0.0);
  const wc::ConstantSpeedTrajectory circle(Eigen::Vector3d::Zero(), 0.6, 0.4);
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(n));
  wc::models::run_closed_loop(loop, circle, plant, n / cfg.rate_hz,
                              [&out](double, const wc::Reference& r, const wc::Command&,
                                     const wc::models::PlantSimulator& pl) {
                                out.push_back({pl.measurements(), pl.oracle(), r});
                              });
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::max(100, std::atoi(argv[1])) : 20000;
  const std::vector<Sample> inputs = record_inputs(steps);
  std::printf("%-22s %-9s %9s %9s %9s %9s  %s\n", "law", "state", "mean_us", "p50_us", "p99_us",
              "max_us", "budget 5 us (p99)");
  bool all_ok = true;
  std::vector<double> t_us(inputs.size());
  // one row: the loop configured with source and estimator, timed per step against budget
  auto time_law = [&](const char* name, wc::StateSource src, wc::EstimatorKind estimator,
                      double budget_us, const char* label, bool traction = true) {
    wc::LoopConfig cfg;
    cfg.platform = wc::models::example_platform();
    cfg.state_source = src;
    cfg.estimator = estimator;
    cfg.traction.enabled = traction;
    wc::ControlLoop loop;
    if (loop.configure(cfg, name, wc::GainSet{}) != wc::Status::kOk) return;
    loop.reset(inputs.front().o.pose_P, inputs.front().m.t_s - 0.005);
    // time each step; the sink keeps the optimiser from dropping the work
    volatile double sink = 0.0;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const Sample& s = inputs[k];
      const auto t0 = std::chrono::steady_clock::now();
      const wc::Command c = loop.step(s.m, &s.o, s.r);
      const auto t1 = std::chrono::steady_clock::now();
      sink = sink + c.torque_Nm.x();
      t_us[k] = std::chrono::duration<double, std::micro>(t1 - t0).count();
    }
    double mean = 0.0;
    for (double t : t_us) mean += t;
    mean /= static_cast<double>(t_us.size());
    std::vector<double> sorted = t_us;
    std::sort(sorted.begin(), sorted.end());
    const double p50 = sorted[sorted.size() / 2];
    const double p99 = sorted[sorted.size() * 99 / 100];
    const bool ok = p99 <= budget_us;
    all_ok = all_ok && ok;
    std::printf("%-22s %-9s %9.3f %9.3f %9.3f %9.3f  %s\n", name, label, mean, p50, p99,
                sorted.back(), ok ? "ok" : "OVER");
  };
  for (const char* name : wc::law_names()) {
    for (const wc::StateSource src : {wc::StateSource::kEstimated, wc::StateSource::kOracle}) {
      wc::ControlLoop probe;
      wc::LoopConfig cfg;
      cfg.platform = wc::models::example_platform();
      if (probe.configure(cfg, name, wc::GainSet{}) != wc::Status::kOk) continue;
      if (src == wc::StateSource::kEstimated && probe.law()->needs_friction_state()) continue;
      time_law(name, src, wc::EstimatorKind::kChain, kBudget_us,
               src == wc::StateSource::kOracle ? "oracle" : "estimated");
    }
  }
  std::printf("\nwith the slip-model EKF (estimator ekf, estimated states), budget %.0f us (p99)\n",
              kEkfBudget_us);
  for (const char* name : wc::law_names()) {
    time_law(name, wc::StateSource::kEstimated, wc::EstimatorKind::kEkf, kEkfBudget_us, "ekf");
  }
  std::printf("\nthe same with the traction stage off, budget %.0f us (p99)\n", kEkfBudget_us);
  for (const char* name : wc::law_names()) {
    time_law(name, wc::StateSource::kEstimated, wc::EstimatorKind::kEkf, kEkfBudget_us, "ekf-off",
             false);
  }
  return all_ok ? 0 : 1;
}
