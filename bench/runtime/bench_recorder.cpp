// The flight recorder's cost to the chair's 200 Hz loop: the runtime's own period (the
// simulated chair, ChairController, the fixed-rate loop of wheeltwin-controller with
// SCHED_FIFO and mlockall where permitted) run for the same time without and with the
// flight recorder, alternating in rounds so that both see the same machine load, printing deadline
// misses, wake-up jitter and the period's work time for each, then the log read back (records
// written, lost, CRC errors). Also times FlightRecorder::record alone. Usage: bench_recorder
// [seconds per phase, default 60] [log directory, default the system's temporary directory].
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/runtime/log_reader.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/runtime/simulated_hardware.hpp"

namespace rt = wheeltwin::runtime;

namespace {

struct Phase {
  rt::LoopStats stats;
  std::vector<double> work_us;  // each period's work, recording included
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// one run of the runtime's loop on the simulated chair driving forward after 1 s
void run_phase(const rt::RuntimeConfig& cfg, double seconds, rt::FlightRecorder* recorder,
               Phase* out) {
  rt::ChairController controller;
  controller.configure(cfg);
  rt::SimPlantParams sp;
  sp.platform = cfg.loop.platform;
  sp.motor = cfg.motor;
  sp.pwm_watchdog_s = cfg.safety.loop_overrun_s;
  rt::SimulatedHardware sim(sp);
  // the loop counts on from the phase's earlier rounds
  const std::uint64_t cycles =
      out->stats.cycles + static_cast<std::uint64_t>(seconds * cfg.loop.rate_hz);
  out->work_us.reserve(cycles);
  const std::atomic<bool> stop{false};
  rt::SensorSample sample;
  double t0 = -1.0;
  rt::run_fixed_rate(
      controller.period_s(), cycles, stop,
      [&](double t_abs) {
        if (t0 < 0.0) t0 = t_abs;
        const double t = t_abs - t0;
        sim.inputs().joystick.y() = t > 1.0 ? 0.5 : 0.0;
        const bool ok = sim.read(t, &sample);
        const rt::StepReport rep = controller.step(sample, ok, nullptr, t);
        sim.write(rep.actuation);
        if (recorder != nullptr) {
          rt::PeriodRecord r;
          rt::fill_period(controller, rep, sample, ok, nullptr, &r);
          r.timing = rt::period_timing(t, t_abs, out->stats);
          recorder->record(r);
        }
        out->work_us.push_back((now_s() - t_abs) * 1e6 -
                               static_cast<double>(out->stats.last_late_ns) * 1e-3);
      },
      &out->stats);
}

void print_phase(const char* name, const Phase& p) {
  std::printf("%-14s %9llu %8llu %10.1f %10.1f %10.1f %10.1f %10.1f %10.1f\n", name,
              static_cast<unsigned long long>(p.stats.cycles),
              static_cast<unsigned long long>(p.stats.deadline_misses),
              p.stats.jitter.quantile_s(0.99) * 1e6, p.stats.jitter.quantile_s(0.999) * 1e6,
              p.stats.jitter.max_s() * 1e6, quantile(p.work_us, 0.5), quantile(p.work_us, 0.999),
              quantile(p.work_us, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  const std::filesystem::path dir =
      argc > 2 ? std::filesystem::path(argv[2]) : std::filesystem::temp_directory_path();
  if (!(seconds > 0.0)) {
    std::fprintf(stderr, "usage: bench_recorder [seconds per phase > 0] [log directory]\n");
    return 2;
  }
  const rt::RuntimeConfig cfg = rt::parse_config("", "(defaults)");
  const rt::RealtimeSetup setup = rt::setup_realtime(80);
  std::printf("%s", setup.report.c_str());

  // the record path alone: pack and push, the writer draining on its own thread
  {
    rt::FlightRecorder rec;
    std::string error;
    const auto path = dir / "bench_recorder_push.wtlog";
    if (!rec.open(path.string(), rt::runtime_identity(cfg), rt::runtime_channels(), {}, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    rt::PeriodRecord r;
    const int n = 20000;
    std::vector<double> ns;
    ns.reserve(n);
    for (int i = 0; i < n; ++i) {
      r.timing.cycle = static_cast<std::uint64_t>(i);
      const double a = now_s();
      rec.record(r);
      ns.push_back((now_s() - a) * 1e9);
      // at the loop's pace in bursts, so that the writer keeps up as it does at 200 Hz
      if (i % 512 == 511) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    rec.close();
    std::printf(
        "FlightRecorder::record: %zu channels, %zu bytes per record: p50 %.0f ns, "
        "p99.9 %.0f ns, max %.0f ns (%d records, %llu lost)\n",
        rt::runtime_channels().size(), rec.writer().payload_bytes(), quantile(ns, 0.5),
        quantile(ns, 0.999), quantile(ns, 1.0), n,
        static_cast<unsigned long long>(rec.writer().records_lost()));
    std::filesystem::remove(path);
  }

  // the runtime's loop without and with the flight recorder, alternating in 10 rounds so that
  // both see the same machine load
  Phase off, on;
  rt::FlightRecorder rec;
  std::string error;
  const auto log = dir / "bench_recorder.wtlog";
  if (!rec.open(log.string(), rt::runtime_identity(cfg), rt::runtime_channels(), cfg.logging.writer,
                &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const int rounds = 10;
  for (int k = 0; k < rounds; ++k) {
    run_phase(cfg, seconds / rounds, nullptr, &off);
    run_phase(cfg, seconds / rounds, &rec, &on);
  }
  rec.close();
  std::printf("\n%.0f s per phase at %.0f Hz, alternating in %d rounds in one process\n", seconds,
              cfg.loop.rate_hz, rounds);
  std::printf("%-14s %9s %8s %10s %10s %10s %10s %10s %10s\n", "phase", "periods", "misses",
              "wake p99", "wake p99.9", "wake max", "work p50", "work p99.9", "work max");
  std::printf("%-14s %9s %8s %10s %10s %10s %10s %10s %10s\n", "", "", "", "[us]", "[us]", "[us]",
              "[us]", "[us]", "[us]");
  print_phase("no log", off);
  print_phase("flight log", on);
  try {
    const rt::flightlog::LogData d = rt::flightlog::read_log(log.string());
    std::printf(
        "\nlog %s: %llu bytes, %zu records read, %llu lost (writer %llu), %llu CRC errors, "
        "closed cleanly %s\n",
        log.string().c_str(), static_cast<unsigned long long>(d.file_bytes), d.records(),
        static_cast<unsigned long long>(std::max(d.lost_reported, d.seq_gaps)),
        static_cast<unsigned long long>(rec.writer().records_lost()),
        static_cast<unsigned long long>(d.crc_errors), d.clean_end ? "yes" : "no");
    std::filesystem::remove(log);
    return d.records() == on.stats.cycles ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
