// wheeltwin-controller: the chair's main controller. A fixed-rate loop drives the library's
// ControlLoop through the safety supervisor and a hardware backend (sim or link), takes
// automatic commands from a host over the authenticated link and sends telemetry back.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/command_link.hpp"
#include "wheeltwin/runtime/link_hardware.hpp"
#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/runtime/simulated_hardware.hpp"

namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_local_reset{false};

void on_signal(int) {
  g_stop.store(true);
}

struct Options {
  std::string config;
  std::string gains;
  double duration_s = 0.0;
  double sim_joystick_y = 0.0;
  int fifo_priority = 80;
};

void usage() {
  std::fprintf(stderr,
               "usage: wheeltwin-controller [--config FILE] [--gains best_gains.yaml]\n"
               "         [--duration S] [--sim-joystick Y] [--fifo-priority P]\n"
               "  --duration S      stop after S seconds (default: until SIGINT/SIGTERM)\n"
               "  --sim-joystick Y  sim backend: joystick forward deflection after 1 s\n"
               "  type 'reset' + Enter on stdin for the local over-temperature reset\n");
}

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--config" && has_value) {
      o->config = argv[++i];
    } else if (a == "--gains" && has_value) {
      o->gains = argv[++i];
    } else if (a == "--duration" && has_value) {
      o->duration_s = std::atof(argv[++i]);
    } else if (a == "--sim-joystick" && has_value) {
      o->sim_joystick_y = std::atof(argv[++i]);
    } else if (a == "--fifo-priority" && has_value) {
      o->fifo_priority = std::atoi(argv[++i]);
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wheeltwin::runtime;
  Options opt;
  if (!parse(argc, argv, &opt)) {
    usage();
    return 2;
  }

  // configuration
  RuntimeConfig cfg;
  try {
    cfg = opt.config.empty() ? parse_config("", "(defaults)") : load_config(opt.config);
    if (!opt.gains.empty()) apply_gains_file(opt.gains, &cfg);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  ChairController controller;
  if (controller.configure(cfg) != wheeltwin::control::Status::kOk) {
    std::fprintf(stderr, "wheeltwin-controller: the library rejected the configuration\n");
    return 1;
  }

  // link key, host link and hardware backend
  LinkKey key{};
  std::string err;
  if (!cfg.key_file.empty() && !load_key_file(cfg.key_file, &key, &err)) {
    std::fprintf(stderr, "%s: link.key_file = %s\n", cfg.key_file_location.c_str(), err.c_str());
    return 1;
  }
  std::unique_ptr<CommandLink> host;
  if (!cfg.key_file.empty()) {
    auto ep = LinkEndpoint::open(cfg.host_link, key, &err);
    if (!ep) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    host = std::make_unique<CommandLink>(std::move(ep));
  } else {
    std::fprintf(stderr, "link: no key_file configured: host commands and telemetry disabled\n");
  }
  std::unique_ptr<Hardware> hw;
  SimulatedHardware* sim = nullptr;
  if (cfg.backend == Backend::kLink) {
    auto ep = LinkEndpoint::open(cfg.chair_link, key, &err);
    if (!ep) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    hw = std::make_unique<LinkHardware>(std::move(ep), 2.0 * controller.period_s());
  } else {
    SimPlantParams sp;
    sp.platform = cfg.loop.platform;
    sp.motor = cfg.motor;
    sp.pwm_watchdog_s = cfg.safety.loop_overrun_s;
    auto s = std::make_unique<SimulatedHardware>(sp);
    sim = s.get();
    hw = std::move(s);
  }

  // local console: the only way to reset a latched over-temperature shutdown
  std::thread console([] {
    std::string line;
    while (!g_stop.load() && std::getline(std::cin, line)) {
      if (line == "reset") g_local_reset.store(true);
    }
  });
  console.detach();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  // real time, then the loop
  const RealtimeSetup rt = setup_realtime(opt.fifo_priority);
  std::fprintf(stderr, "%s", rt.report.c_str());
  std::fprintf(stderr, "wheeltwin-controller: law %s, %.0f Hz, backend %s\n", cfg.law.c_str(),
               cfg.loop.rate_hz, hw->name());
  const std::uint64_t cycles =
      opt.duration_s > 0.0 ? static_cast<std::uint64_t>(opt.duration_s * cfg.loop.rate_hz) : 0;
  LoopStats stats;
  SensorSample sample;
  StepReport last;
  double t0 = -1.0;
  std::uint64_t k = 0;
  run_fixed_rate(
      controller.period_s(), cycles, g_stop,
      [&](double t_abs) {
        if (t0 < 0.0) t0 = t_abs;
        const double t = t_abs - t0;
        if (sim != nullptr) {
          sim->inputs().joystick.y() = t > 1.0 ? opt.sim_joystick_y : 0.0;
          sim->inputs().local_reset = g_local_reset.exchange(false);
        } else {
          if (g_local_reset.exchange(false))
            static_cast<LinkHardware*>(hw.get())->press_local_reset();
        }
        const bool ok = hw->read(t, &sample);
        const MotionCommand* cmd = host ? host->poll(t) : nullptr;
        last = controller.step(sample, ok, cmd, t);
        hw->write(last.actuation);
        if (host && ++k % 10 == 0) host->send_telemetry(t, last, controller);
      },
      &stats);

  // leave the drive stopped and unpowered
  hw->write(Actuation{});
  std::printf("cycles %llu, deadline misses %llu, jitter p99 %.1f us, p99.9 %.1f us, max %.1f us\n",
              static_cast<unsigned long long>(stats.cycles),
              static_cast<unsigned long long>(stats.deadline_misses),
              stats.jitter.quantile_s(0.99) * 1e6, stats.jitter.quantile_s(0.999) * 1e6,
              stats.jitter.max_s() * 1e6);
  std::printf(
      "final: faults 0x%x, mode %s, setpoint v %.3f m/s, pwm %.2f %.2f, estimated v %.3f m/s\n",
      last.safety.faults, last.safety.mode == Mode::kManual ? "manual" : "automatic",
      last.safety.setpoint.x(), last.actuation.pwm.x(), last.actuation.pwm.y(),
      controller.loop().state().eta.x());
  return 0;
}
