// bench_run_memory: peak resident memory of one `wheeltwin run` against its simulated
// duration, and of rendering a short window of the longest run's video.
//
//   bench_run_memory [--bin WHEELTWIN] [--scenario YAML] [--durations 60,600,3600]
//                    [--render-seconds 2] [--out DIR]
//
// Each duration runs the scenario (default: bench/memory/long_circle.yaml, T4.1's circle at a
// 5 ms step, logged at 100 Hz) with duration_s replaced, in a child process whose peak RSS the
// kernel reports (wait4). Prints one line per duration: simulated s, rows, wall s, peak RSS MB, and
// the bytes per logged row above the shortest run; then the render line.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct ChildUsage {
  int status = -1;
  double peak_rss_mb = 0;
  double wall_s = 0;
};

// runs argv as a child (output to log), waits and reports its peak RSS and wall time
ChildUsage run_child(const std::vector<std::string>& args, const fs::path& log) {
  ChildUsage u;
  std::fflush(stdout);  // the child must not repeat what is buffered
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (std::freopen(log.c_str(), "w", stdout) == nullptr) _exit(126);
    dup2(fileno(stdout), 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  rusage ru{};
  int status = 0;
  wait4(pid, &status, 0, &ru);
  u.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  u.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  u.peak_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // kB on Linux
  return u;
}

std::size_t count_lines(const fs::path& p) {
  std::ifstream f(p);
  std::size_t n = 0;
  std::string line;
  while (std::getline(f, line)) ++n;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::string bin = WHEELTWIN_BIN;
  fs::path scenario = fs::path(WHEELTWIN_SOURCE_DIR) / "bench/memory/long_circle.yaml";
  std::vector<double> durations = {60, 600, 3600};
  double render_seconds = 2.0;
  fs::path out = fs::temp_directory_path() / "wheeltwin_bench_memory";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--bin") {
      bin = v;
    } else if (a == "--scenario") {
      scenario = v;
    } else if (a == "--durations") {
      durations.clear();
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ',')) durations.push_back(std::atof(item.c_str()));
    } else if (a == "--render-seconds") {
      render_seconds = std::atof(v.c_str());
    } else if (a == "--out") {
      out = v;
    } else {
      std::fprintf(stderr, "bench_run_memory: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::ifstream in(scenario);
  if (!in) {
    std::fprintf(stderr, "bench_run_memory: %s: cannot read\n", scenario.c_str());
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  fs::create_directories(out);

  std::printf("%s on %s\n%10s %9s %8s %12s %14s\n", bin.c_str(), scenario.filename().c_str(),
              "sim [s]", "rows", "wall [s]", "peak RSS [MB]", "bytes/row more");
  double first_rss = 0, first_rows = 0;
  fs::path longest;
  for (double d : durations) {
    const std::string yaml = std::regex_replace(text.str(), std::regex("(^|\\n)duration_s:[^\\n]*"),
                                                "$1duration_s: " + std::to_string(d));
    const fs::path dir = out / ("run_" + std::to_string(static_cast<long>(d)));
    const fs::path file = out / ("scenario_" + std::to_string(static_cast<long>(d)) + ".yaml");
    std::ofstream(file) << yaml;
    fs::remove_all(dir);
    const ChildUsage u = run_child({bin, "run", file.string(), "--out", dir.string(), "-q"},
                                   out / ("run_" + std::to_string(static_cast<long>(d)) + ".log"));
    if (u.status != 0 && u.status != 1) {
      std::fprintf(stderr, "bench_run_memory: run of %g s exited %d (see %s)\n", d, u.status,
                   out.c_str());
      return 1;
    }
    const double rows = static_cast<double>(count_lines(dir / "timeseries.csv")) - 1;
    if (first_rows == 0) {
      first_rows = rows;
      first_rss = u.peak_rss_mb;
    }
    const double per_row =
        rows > first_rows ? (u.peak_rss_mb - first_rss) * 1048576.0 / (rows - first_rows) : 0.0;
    std::printf("%10g %9.0f %8.1f %12.1f %14.1f\n", d, rows, u.wall_s, u.peak_rss_mb, per_row);
    std::fflush(stdout);
    longest = dir;
  }
  // rendering reads the run's whole timeseries and replay: a short window of the longest run
  if (render_seconds > 0 && !longest.empty()) {
    const ChildUsage u =
        run_child({bin, "render", longest.string(), "--out", (out / "render.mp4").string(),
                   "--from", "0", "--to", std::to_string(render_seconds), "--quality", "fast"},
                  out / "render.log");
    std::printf("render of %s (%g s window): exit %d, %.1f s wall, peak RSS %.1f MB\n",
                longest.filename().c_str(), render_seconds, u.status, u.wall_s, u.peak_rss_mb);
  }
  return 0;
}
