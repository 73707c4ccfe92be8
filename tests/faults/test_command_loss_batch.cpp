// The stopping-distance distribution of the command-loss Monte Carlo studies: the first 20
// samples of each in the default suite, all 1000 behind the label long
// (WHEELTWIN_FAULT_SAMPLES overrides the count). Every run must stop within the bound of
// the watchdog and the emergency deceleration from the speed limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <thread>

#include "sil_harness.hpp"
#include "wheeltwin/batch/run_plan.hpp"

namespace wheeltwin::faults::test {
namespace {

struct Distribution {
  double mean = 0.0, p95 = 0.0, max = 0.0;
  std::size_t runs = 0, failed = 0;
};

// runs the first count samples of file on every core; stopping distances from the loss
Distribution study(const char* file, std::size_t count) {
  std::vector<batch::RunSpec> runs = batch::expand_file(fault_scenario(file));
  runs.resize(std::min(count, runs.size()));
  std::vector<double> d(runs.size(), std::nan(""));
  std::atomic<std::size_t> next{0}, failed{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < runs.size();) {
      const scenario::Scenario& s = runs[i].scenario;
      const run::RunResult r = run::run_scenario(s);
      if (r.status != run::RunStatus::kOk) {
        ++failed;
        continue;
      }
      d[i] = stopping_distance_from(r.recorder.rows(), scenario::earliest_fault_onset_s(s.faults));
    }
  };
  std::vector<std::thread> pool(std::max(1u, std::thread::hardware_concurrency()));
  for (auto& t : pool) t = std::thread(worker);
  for (auto& t : pool) t.join();
  Distribution out;
  out.runs = runs.size();
  out.failed = failed;
  std::vector<double> ok;
  for (double v : d) {
    if (std::isfinite(v)) ok.push_back(v);
  }
  if (ok.empty()) return out;
  const std::size_t worst =
      static_cast<std::size_t>(std::max_element(d.begin(), d.end(),
                                                [](double a, double b) {
                                                  return std::isnan(a) || (!std::isnan(b) && a < b);
                                                }) -
                               d.begin());
  std::printf("%s: longest stop %.4f m at %s\n", file, d[worst],
              batch::describe(runs[worst].sample_values).c_str());
  std::sort(ok.begin(), ok.end());
  out.mean = std::accumulate(ok.begin(), ok.end(), 0.0) / static_cast<double>(ok.size());
  out.p95 = ok[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(ok.size()))) - 1];
  out.max = ok.back();
  std::printf("%s: %zu runs (%zu failed): stopping distance mean %.4f m, p95 %.4f m, max %.4f m\n",
              file, out.runs, out.failed, out.mean, out.p95, out.max);
  return out;
}

// flat: the bound from the speed limit v, v (command_timeout + one period) + v^2 / (2 a_em)
// (chair/config/chair.yaml's limits), plus 0.1 m of tracking lag behind the ramped reference
// for the heaviest occupant; downhill on 6 deg: no runaway, every run at rest within 1 m (the
// heavy, slippery samples overrun the emergency ramp: docs/faults.md)
constexpr double kFlatBound_m = 1.0 * (0.1 + 0.005) + 1.0 / (2.0 * 2.0) + 0.1;
constexpr double kSlopeBound_m = 1.0;

std::size_t samples(std::size_t fallback) {
  const char* env = std::getenv("WHEELTWIN_FAULT_SAMPLES");
  return env ? static_cast<std::size_t>(std::strtoul(env, nullptr, 10)) : fallback;
}

void check(const char* file, std::size_t count, double bound_m) {
  const Distribution d = study(file, count);
  EXPECT_EQ(d.runs, count);
  EXPECT_EQ(d.failed, 0u);
  EXPECT_GT(d.mean, 0.0);
  EXPECT_LE(d.max, bound_m);
}

// built twice: the default suite's 20-sample checks, and (WHEELTWIN_FAULT_DISTRIBUTION) the
// 1000-sample distributions behind the label long
#ifndef WHEELTWIN_FAULT_DISTRIBUTION
TEST(CommandLossBatch, TwentyFlatSamplesStopWithinTheBound) {
  check("command_loss_flat.yaml", samples(20), kFlatBound_m);
}

TEST(CommandLossBatch, TwentySlopeSamplesStopWithinTheBound) {
  check("command_loss_slope6.yaml", samples(20), kSlopeBound_m);
}
#else
TEST(CommandLossDistribution, ThousandFlatSamplesStopWithinTheBound) {
  check("command_loss_flat.yaml", samples(1000), kFlatBound_m);
}

TEST(CommandLossDistribution, ThousandSlopeSamplesStopWithinTheBound) {
  check("command_loss_slope6.yaml", samples(1000), kSlopeBound_m);
}
#endif

}  // namespace
}  // namespace wheeltwin::faults::test
