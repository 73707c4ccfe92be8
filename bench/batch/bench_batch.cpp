// Batch throughput on a fixed sweep (bench/batch/throughput_sweep.yaml, 24 runs of 3 s): runs/s
// with 1 and with 2 workers in one process, the scaling ratio (target >= 1.8 on 2 free cores), and
// the memory a worker adds (peak RSS growth over the 1-worker pass). usage: bench_batch [reps=2]
// [max_workers=2]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "wheeltwin/batch/executor.hpp"
#include "wheeltwin/batch/run_plan.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// resident set size now [MiB] (VmRSS of /proc/self/status)
double rss_mib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  }
  return 0.0;
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 2;
  const int max_workers = argc > 2 ? std::atoi(argv[2]) : 2;
  namespace wb = wheeltwin::batch;
  const wb::RunPlan plan =
      wb::make_plan({WHEELTWIN_SOURCE_DIR "/bench/batch/throughput_sweep.yaml"});
  wb::ModelCache models;
  std::vector<const wheeltwin::scenario::Scenario*> scenarios;
  for (const auto& r : plan.runs) scenarios.push_back(&r.scenario);
  const double rss_before_models = rss_mib();
  models.prepare(scenarios);
  const double rss_models = rss_mib();
  std::printf("bench_batch: %zu runs of %.1f s simulated, %zu distinct models (%.1f MiB)\n",
              plan.runs.size(), plan.runs.front().scenario.duration_s, models.plants(),
              rss_models - rss_before_models);

  // runs/s per worker count, interleaved repetitions, best of reps
  std::vector<double> best(static_cast<std::size_t>(max_workers) + 1, 0.0);
  // peak RSS after the first pass of each worker count: the step is what a worker adds
  std::vector<double> peak_after(best.size(), 0.0);
  for (int rep = 0; rep < reps; ++rep) {
    for (int w = 1; w <= max_workers; ++w) {
      const auto t0 = Clock::now();
      wb::parallel_for(plan.runs.size(), w, [&](std::size_t i) {
        const auto r = models.run(plan.runs[i].scenario);
        if (r.status != wheeltwin::run::RunStatus::kOk)
          std::fprintf(stderr, "run %zu: %s\n", i, r.cause.c_str());
      });
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      best[w] = std::max(best[w], static_cast<double>(plan.runs.size()) / s);
      if (rep == 0) peak_after[w] = peak_rss_mib();
    }
  }
  for (int w = 1; w <= max_workers; ++w) {
    std::printf("  %d worker%s: %.2f runs/s (x%.2f of 1 worker)\n", w, w > 1 ? "s" : " ", best[w],
                best[w] / best[1]);
  }
  std::printf("  memory: models %.1f MiB shared; peak RSS %.1f MiB with 1 worker",
              rss_models - rss_before_models, peak_after[1]);
  for (int w = 2; w <= max_workers; ++w)
    std::printf(", +%.1f MiB for worker %d", peak_after[w] - peak_after[w - 1], w);
  std::printf("\n");
  return 0;
}
