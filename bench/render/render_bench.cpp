// bench_render: wall time of rendering a video of a run (synthesised when none is given).
//
//   bench_render [--run DIR] [--model MJCF] [--seconds 20] [--size 1280x720] [--fps 30]
//                [--quality fast|pretty|both] [--out DIR]
//
// Without --run it drives --model (default models/wheelchair.xml) around a 1.5 m circle for
// --seconds with a road patch layout, then renders it. Prints one line per preset: frames,
// wall time [s], frames per second, and the ratio to real time.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "wheeltwin/render/render_runs.hpp"
#include "wheeltwin/render/synthetic_run.hpp"

using namespace wheeltwin::render;

// cpu seconds used so far by this process and by its finished children (the encoder)
double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int main(int argc, char** argv) {
  std::filesystem::path run;
  std::filesystem::path model = WHEELTWIN_DEFAULT_MODEL;
  std::filesystem::path out = std::filesystem::temp_directory_path() / "wheeltwin_bench_render";
  double seconds = 20.0;
  std::string quality = "both";
  RenderOptions options;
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

  // one video per preset, timed
  const std::filesystem::path runs[] = {run};
  for (const char* name : {"fast", "pretty"}) {
    if (quality != "both" && quality != name) continue;
    parse_quality(name, options.quality);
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
    const double cpu = cpu_seconds(RUSAGE_SELF) - cpu0;
    const double enc = cpu_seconds(RUSAGE_CHILDREN) - enc0;
    const int frames = static_cast<int>(std::floor(seconds * options.fps + 1e-9)) + 1;
    std::printf(
        "%-6s %dx%d %g fps: %d frames in %.2f s wall (%.1f frames/s, %.2fx real time); "
        "cpu: renderer %.2f s, encoder %.2f s\n",
        name, options.width, options.height, options.fps, frames, wall, frames / wall,
        seconds / wall, cpu, enc);
  }
  return 0;
}
