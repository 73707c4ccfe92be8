// bench_render: wall time of rendering a video of a run (synthesised when none is given).
//
//   bench_render [--run DIR] [--model MJCF] [--seconds 20] [--size 1280x720] [--fps 30]
//                [--quality fast|pretty|both] [--repeat 5] [--profile yes|no] [--out DIR]
//
// Without --run it drives --model (default models/wheelchair.xml) around a 1.5 m circle for
// --seconds with a road patch layout, then renders it. Per preset: each of --repeat videos
// (wall time, CPU time of the renderer process and of the encoder), their median, min and
// max, and with --profile (default yes) one more video timed per stage (scene update,
// mjr_render, HUD and insets, readback, encoder hand-over) in CPU and wall ms per frame.
// Wall time is noisy on a shared machine: compare CPU times, and binaries in one session.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/render/render_runs.hpp"
#include "wheeltwin/render/synthetic_run.hpp"

using namespace wheeltwin::render;

// cpu seconds used so far by this process and by its finished children (the encoder)
double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// median, smallest and largest of xs
struct Spread {
  double median = 0, min = 0, max = 0;
};
Spread spread(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  const std::size_t n = xs.size();
  return {n % 2 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]), xs.front(), xs.back()};
}

int main(int argc, char** argv) {
  std::filesystem::path run;
  std::filesystem::path model = WHEELTWIN_DEFAULT_MODEL;
  std::filesystem::path out = std::filesystem::temp_directory_path() / "wheeltwin_bench_render";
  double seconds = 20.0;
  std::string quality = "both";
  RenderOptions options;
  int repeat = 5;
  bool profile_stages = true;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const std::string v = argv[i + 1];
    if (a == "--run") {
      run = v;
    } else if (a == "--model") {
      model = v;
    } else if (a == "--seconds") {
      seconds = std::atof(v.c_str());
    } else if (a == "--size") {
      if (!parse_size(v, options.width, options.height)) return 2;
    } else if (a == "--fps") {
      options.fps = std::atof(v.c_str());
    } else if (a == "--quality") {
      quality = v;
    } else if (a == "--repeat") {
      repeat = std::max(1, std::atoi(v.c_str()));
    } else if (a == "--profile") {
      profile_stages = v == "1" || v == "yes";
    } else if (a == "--out") {
      out = v;
    } else {
      std::fprintf(stderr, "bench_render: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::filesystem::create_directories(out);

  // the run: given, or synthesised around the model
  if (run.empty()) {
    SyntheticRunSpec spec;
    spec.duration_s = seconds;
    spec.model = model;
    spec.lag_s = 1.0;
    std::string error;
    run = out / "run";
    if (!write_synthetic_run(run, spec, error)) {
      std::fprintf(stderr, "bench_render: %s\n", error.c_str());
      return 1;
    }
  }

  // one video per preset, timed repeat times (median and spread), then once with the stage
  // profile (which finishes the GL pipeline after each stage)
  const std::filesystem::path runs[] = {run};
  for (const char* name : {"fast", "pretty"}) {
    if (quality != "both" && quality != name) continue;
    parse_quality(name, options.quality);
    const int frames = static_cast<int>(std::floor(seconds * options.fps + 1e-9)) + 1;
    std::vector<double> walls, cpus, encs;
    for (int k = 0; k < repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds(RUSAGE_SELF);
      const double enc0 = cpu_seconds(RUSAGE_CHILDREN);
      const Result r = render_runs(runs, out / (std::string(name) + ".mp4"), options);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!r.ok) {
        std::fprintf(stderr, "bench_render: %s\n", r.error.c_str());
        return 1;
      }
      walls.push_back(wall);
      cpus.push_back(cpu_seconds(RUSAGE_SELF) - cpu0);
      encs.push_back(cpu_seconds(RUSAGE_CHILDREN) - enc0);
      std::printf("%-6s run %d: %.2f s wall, cpu renderer %.2f s, encoder %.2f s\n", name, k + 1,
                  wall, cpus.back(), encs.back());
      std::fflush(stdout);
    }
    const Spread w = spread(walls), c = spread(cpus), e = spread(encs);
    std::printf(
        "%-6s %dx%d %g fps, %d frames, %d runs: wall median %.2f s (min %.2f, max %.2f; %.2fx "
        "real time); cpu median renderer %.2f s (%.2f-%.2f), encoder %.2f s (%.2f-%.2f), "
        "%.1f ms cpu per frame in all\n",
        name, options.width, options.height, options.fps, frames, repeat, w.median, w.min, w.max,
        seconds / w.median, c.median, c.min, c.max, e.median, e.min, e.max,
        1e3 * (c.median + e.median) / frames);
    if (profile_stages) {
      RenderProfile p;
      const double enc0 = cpu_seconds(RUSAGE_CHILDREN);
      const Result r = render_runs(runs, out / (std::string(name) + "_profiled.mp4"), options, &p);
      if (!r.ok) {
        std::fprintf(stderr, "bench_render: %s\n", r.error.c_str());
        return 1;
      }
      std::printf("%-6s stages per frame (profiled run, cpu of this process | wall):", name);
      for (int i = 0; i < kRenderStages; ++i) {
        std::printf(" %s %.2f | %.2f ms;", kRenderStageNames[i], 1e3 * p.cpu_s[i] / p.frames,
                    1e3 * p.wall_s[i] / p.frames);
      }
      std::printf(" encoder process %.2f ms cpu\n",
                  1e3 * (cpu_seconds(RUSAGE_CHILDREN) - enc0) / p.frames);
    }
  }
  return 0;
}
