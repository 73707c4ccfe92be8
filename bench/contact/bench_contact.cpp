// The same chair, one process: wall time of a driven run with MuJoCo's native drive-wheel
// friction and with the LuGre tyre (1 ms), and the LuGre tyre at 2 ms.
// Usage: bench_contact [simulated seconds per run, default 20] [repeats, default 3]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "contact/contact_factory.hpp"
#include "scenario/road_loader.hpp"
#include "sim/simulation.hpp"

namespace wt = wheeltwin;

namespace {

struct Timing {
  double wall_s = 0.0;
  bool ok = true;
};

// T5.1's reference (1.5 m/s, 1 rad/s) tracked by a 200 Hz wheel-speed servo
Timing drive(const std::string& contact, double timestep_s, double duration_s) {
  wt::scenario::RoadSpec road;
  road.contact = contact;
  road.tyre = wt::scenario::load_tyre(wt::scenario::tyre_file("wheelchair_pneumatic_indoor"));
  wt::sim::PlantChanges c;
  c.nuserdata = wt::contact::contact_state_size(road);
  c.timestep_s = timestep_s;
  const wt::sim::ChairModel base = wt::sim::load_chair_model(WHEELTWIN_BENCH_MODEL, c);
  const wt::sim::ChairModel plant = wt::contact::prepare_chair(base, road);
  wt::sim::Simulation run(plant, wt::contact::make_contact_model(road, plant), {});
  Timing out;
  out.ok = run.reset(0.0, 0.0, 0.0).ok;
  const double R = plant.platform.R_m, r = plant.platform.r_m;
  const double target[2] = {(1.5 + R) / r, (1.5 - R) / r};
  const long n = std::lround(duration_s / timestep_s);
  const long every = std::max(1L, std::lround(0.005 / timestep_s));
  double tau[2] = {0.0, 0.0};
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n && out.ok; ++k) {
    if (k % every == 0) {
      for (int i = 0; i < 2; ++i) {
        const double w = run.data()->qvel[plant.ids.wheel_dof[i]];
        tau[i] = std::clamp(20.0 * (target[i] - w), -60.0, 60.0);
      }
    }
    out.ok = run.step(tau[0], tau[1]).ok;
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// keeps the best of the repeats
void keep_best(Timing& b, const Timing& t) {
  b.ok = b.ok && t.ok;
  b.wall_s = std::min(b.wall_s, t.wall_s);
}

}  // namespace

int main(int argc, char** argv) {
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  // interleaved repeats, so that a busy spell of the machine hits every variant alike
  Timing native{1e30, true}, lugre{1e30, true}, lugre2{1e30, true};
  for (int i = 0; i < repeats; ++i) {
    keep_best(native, drive("mujoco", 0.001, duration_s));
    keep_best(lugre, drive("lugre", 0.001, duration_s));
    keep_best(lugre2, drive("lugre", 0.002, duration_s));
  }
  std::printf("simulated %.1f s, best of %d\n", duration_s, repeats);
  std::printf("native  1 ms: %.3f s wall (%s)\n", native.wall_s, native.ok ? "ok" : "diverged");
  std::printf("lugre   1 ms: %.3f s wall (%s)\n", lugre.wall_s, lugre.ok ? "ok" : "diverged");
  std::printf("lugre   2 ms: %.3f s wall (%s)\n", lugre2.wall_s, lugre2.ok ? "ok" : "diverged");
  std::printf("ratio lugre / native at 1 ms: %.3f (target <= 1.10)\n",
              lugre.wall_s / native.wall_s);
  std::printf("speed-up lugre 2 ms over native 1 ms: %.2f x\n", native.wall_s / lugre2.wall_s);
  return (native.ok && lugre.ok && lugre2.ok) ? 0 : 1;
}
