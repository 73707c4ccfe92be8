// Bare mj_step against the full twin loop (controller at 200 Hz, logging on), same chair,
// same process, interleaved repetitions; prints steps/s, the ratio and the real-time factor.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "wheeltwin/contact/native_friction.hpp"
#include "wheeltwin/run/recorder.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/sim/twin_loop.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace ws = wheeltwin::sim;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const double sim_s = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  const auto s = wheeltwin::scenario::load_scenario(
      WHEELTWIN_SOURCE_DIR "/scenarios/dissertation/T4.1_circle_no_slip.yaml");
  const wheeltwin::model::ChairModel chair =
      wheeltwin::model::load_chair_model(s.model, wheeltwin::run::plant_changes(s));
  const mjModel* m = chair.model.get();
  const long n = std::lround(sim_s / m->opt.timestep);

  // (a) bare mj_step with constant torques on the same model
  mjData* d = mj_makeData(m);
  // (b) the twin: controller through ControlLoop, reference, logging into a recorder
  ws::Simulation sim(chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair), {});
  wheeltwin::control::ControlLoop ctl;
  wheeltwin::control::LoopConfig lc;
  lc.platform = chair.platform;
  ctl.configure(lc, s.controller.type, {});
  const auto ref = wheeltwin::run::make_reference(s);
  wheeltwin::run::Recorder rec;
  rec.reserve(static_cast<std::size_t>(sim_s * s.log.rate_hz) + 2, m->nq);

  std::vector<double> bare, twin;
  for (int r = 0; r < reps; ++r) {
    mj_resetData(m, d);
    d->qpos[chair.ids.root_qpos] = 1.0;
    auto t0 = Clock::now();
    for (long k = 0; k < n; ++k) {
      d->ctrl[chair.ids.motor[0]] = 5.0;
      d->ctrl[chair.ids.motor[1]] = 4.0;
      mj_step(m, d);
    }
    bare.push_back(seconds_since(t0));

    sim.reset(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad);
    rec.reserve(static_cast<std::size_t>(sim_s * s.log.rate_hz) + 2, m->nq);
    t0 = Clock::now();
    ws::run_twin(sim, ctl, *ref, {sim_s, s.controller.rate_hz, s.log.rate_hz}, rec);
    twin.push_back(seconds_since(t0));
  }
  mj_deleteData(d);
  std::sort(bare.begin(), bare.end());
  std::sort(twin.begin(), twin.end());
  const double tb = bare[bare.size() / 2], tt = twin[twin.size() / 2];
  std::printf("bench_twin: chair model, %.0f s simulated at %.4g s steps, median of %d\n", sim_s,
              m->opt.timestep, reps);
  std::printf("  bare mj_step   %10.0f steps/s  %6.1fx real time\n", n / tb, sim_s / tb);
  std::printf("  full twin loop %10.0f steps/s  %6.1fx real time (controller %g Hz, log %g Hz)\n",
              n / tt, sim_s / tt, s.controller.rate_hz, s.log.rate_hz);
  std::printf(
      "  ratio twin/bare time %.3f (target <= 1.10); twin real-time factor %.1f (target >= 50)\n",
      tt / tb, sim_s / tt);
  return 0;
}
