// The same chair, one process: wall time of a driven run with MuJoCo's native drive-wheel
// friction and with the LuGre tyre (1 ms), and the LuGre tyre at 2 ms. The three runs are
// built once and advanced in alternating rounds of simulated time, so that a busy spell of the
// machine, or the memory placement of one run, weighs on every variant alike; the ratio is
// the median of the rounds' ratios.
// Usage: bench_contact [simulated seconds per round, default 2] [rounds, default 20]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"
#include "wheeltwin/scenario/road_loader.hpp"
#include "wheeltwin/sim/simulation.hpp"

namespace wt = wheeltwin;

namespace {

// T5.1's reference (1.5 m/s, 1 rad/s) tracked by a 200 Hz wheel-speed servo
class DrivenRun {
 public:
  DrivenRun(const std::string& contact, double timestep_s) : timestep_s_(timestep_s) {
    wt::scenario::RoadSpec road;
    road.contact = *wt::input::parse<wt::scenario::ContactKind>(contact);
    road.tyre = wt::scenario::load_tyre(wt::scenario::tyre_file("wheelchair_pneumatic_indoor"));
    wt::model::PlantChanges c;
    c.nuserdata = wt::contact::contact_state_size(road);
    c.timestep_s = timestep_s;
    const wt::model::ChairModel base = wt::model::load_chair_model(WHEELTWIN_BENCH_MODEL, c);
    plant_ = wt::contact::prepare_chair(base, road);
    run_ = std::make_unique<wt::sim::Simulation>(
        plant_, wt::contact::make_contact_model(road, plant_), wt::sim::PhysicsSettings{});
    ok_ = run_->reset(0.0, 0.0, 0.0).ok;
    target_ = wt::control::wheel_speeds_radps(plant_.platform, {1.5, 1.0});
    every_ = std::max(1L, std::lround(0.005 / timestep_s));
  }

  // advances duration_s of simulated time; returns the wall time [s]
  double advance(double duration_s) {
    const long n = std::lround(duration_s / timestep_s_);
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < n && ok_; ++i, ++k_) {
      if (k_ % every_ == 0) {
        for (int w = 0; w < 2; ++w) {
          const double rate = run_->data()->qvel[plant_.ids.wheel_dof[w]];
          tau_[w] = std::clamp(20.0 * (target_[w] - rate), -60.0, 60.0);
        }
      }
      ok_ = run_->step(tau_[0], tau_[1]).ok;
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  bool ok() const { return ok_; }

 private:
  double timestep_s_;
  wt::model::ChairModel plant_;
  std::unique_ptr<wt::sim::Simulation> run_;
  bool ok_ = true;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();  // wheel spin targets [rad/s]
  double tau_[2] = {0.0, 0.0};
  long every_ = 1, k_ = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const double round_s = argc > 1 ? std::atof(argv[1]) : 2.0;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 20;
  if (!(round_s > 0.0) || rounds < 1) {
    std::fprintf(stderr, "usage: bench_contact [seconds per round > 0] [rounds >= 1]\n");
    return 2;
  }
  DrivenRun native("mujoco", 0.001), lugre("lugre", 0.001), lugre2("lugre", 0.002);
  // warm-up: the servo's start-up and the caches
  native.advance(1.0);
  lugre.advance(1.0);
  lugre2.advance(1.0);
  std::vector<double> ratio, speedup;
  double t_native = 0.0, t_lugre = 0.0, t_lugre2 = 0.0;
  for (int i = 0; i < rounds; ++i) {
    const double a = native.advance(round_s), b = lugre.advance(round_s),
                 c = lugre2.advance(round_s);
    ratio.push_back(b / a);
    speedup.push_back(a / c);
    t_native += a;
    t_lugre += b;
    t_lugre2 += c;
  }
  const double per_step_us = 1e6 / (rounds * round_s / 0.001);
  std::printf("%d rounds of %.1f s simulated (after 1 s of warm-up)\n", rounds, round_s);
  std::printf("native  1 ms: %.2f us per step (%s)\n", t_native * per_step_us,
              native.ok() ? "ok" : "diverged");
  std::printf("lugre   1 ms: %.2f us per step (%s)\n", t_lugre * per_step_us,
              lugre.ok() ? "ok" : "diverged");
  std::printf("lugre   2 ms: %.2f us per step (%s)\n", t_lugre2 * per_step_us * 2.0,
              lugre2.ok() ? "ok" : "diverged");
  std::printf(
      "ratio lugre / native at 1 ms: median %.3f over the rounds, %.3f in total "
      "(target <= 1.10)\n",
      median(ratio), t_lugre / t_native);
  std::printf("speed-up lugre 2 ms over native 1 ms: %.2f x\n", median(speedup));
  return (native.ok() && lugre.ok() && lugre2.ok()) ? 0 : 1;
}
