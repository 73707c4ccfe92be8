// wheeltwin-controller: the chair's main controller. A fixed-rate loop drives the library's
// ControlLoop through the safety supervisor and a hardware backend (sim or link), takes
// automatic commands from a host over the authenticated link and sends telemetry back.
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "wheeltwin/control/c_api.h"
#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/command_link.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/runtime/link_hardware.hpp"
#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/local_reset.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/runtime/simulated_hardware.hpp"
#include "wheeltwin/runtime/strict_number.hpp"

namespace {

using wheeltwin::runtime::strict_number;

std::atomic<bool> g_stop{false};
std::atomic<bool> g_local_reset{false};

void on_signal(int) {
  g_stop.store(true);
}

struct Options {
  std::string config;
  std::string gains;
  std::string log;          // flight recorder file or folder (overrides logging.path)
  double duration_s = 0.0;  // 0: until SIGINT/SIGTERM
  bool sim = false;
  double sim_joystick_y = 0.0;
  int fifo_priority = 80;
  bool help = false;
  bool version = false;
};

constexpr const char* kUsage =
    "usage: wheeltwin-controller [--config FILE] [--gains FILE] [--sim] [--duration S]\n"
    "         [--sim-joystick Y] [--fifo-priority P] [--log FILE|DIR]\n"
    "         | --help | --version\n"
    "  --config FILE     runtime configuration (YAML, e.g. /usr/share/wheeltwin/chair.yaml);\n"
    "                    without it the built-in defaults apply\n"
    "  --gains FILE      gains file (law: + gains:, as `wheeltwin tune` writes best_gains.yaml)\n"
    "                    on top of the configuration's; its law must be the configuration's\n"
    "  --sim             run the internal simulated plant (the sim backend); required unless\n"
    "                    the configuration sets hardware.backend: sim explicitly\n"
    "  --duration S      stop after S seconds, 0 < S <= 1e7 (default: until SIGINT/SIGTERM)\n"
    "  --sim-joystick Y  sim backend: joystick forward deflection in [-1, 1] after 1 s\n"
    "  --fifo-priority P SCHED_FIFO priority of the loop, 1 to 99 (default 80)\n"
    "  --log FILE|DIR    flight recorder: every period into FILE, or a new file in DIR\n"
    "                    (overrides logging.path; docs/log-format.md)\n"
    "  --help            print this help and exit\n"
    "  --version         print the build and the controller library's ABI version and exit\n"
    "  local reset (over-temperature, sensor faults): the configuration's local_reset:\n"
    "  inputs ('reset' + Enter on stdin, a named pipe, a GPIO; docs/deploy.md)\n"
    "exit codes: 0 ran and stopped cleanly; 1 could not start (a link endpoint);\n"
    "  2 bad command line, configuration, gains or key file\n";

// parses argv into o; on a bad command line, writes the reason to *error
bool parse(int argc, char** argv, Options* o, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char** v) {
      if (i + 1 >= argc) {
        *error = a + ": needs a value";
        return false;
      }
      *v = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (a == "--help" || a == "-h") {
      o->help = true;
    } else if (a == "--version") {
      o->version = true;
    } else if (a == "--sim") {
      o->sim = true;
    } else if (a == "--config" || a == "--gains" || a == "--log") {
      if (!value(&v)) return false;
      (a == "--config" ? o->config : a == "--gains" ? o->gains : o->log) = v;
    } else if (a == "--duration") {
      if (!value(&v)) return false;
      if (!strict_number(v, 0.0, 1e7, &o->duration_s) || o->duration_s <= 0.0) {
        *error = std::string("--duration ") + v + ": must be a number of seconds in (0, 1e7]";
        return false;
      }
    } else if (a == "--sim-joystick") {
      if (!value(&v)) return false;
      if (!strict_number(v, -1.0, 1.0, &o->sim_joystick_y)) {
        *error = std::string("--sim-joystick ") + v + ": must be a number in [-1, 1]";
        return false;
      }
    } else if (a == "--fifo-priority") {
      if (!value(&v)) return false;
      double p = 0.0;
      if (!strict_number(v, 1.0, 99.0, &p) || p != std::floor(p)) {
        *error = std::string("--fifo-priority ") + v + ": must be an integer in [1, 99]";
        return false;
      }
      o->fifo_priority = static_cast<int>(p);
    } else {
      *error = a + ": unknown option";
      return false;
    }
  }
  return true;
}

std::string endpoint_text(const wheeltwin::runtime::EndpointConfig& e) {
  return "listening on " + e.bind_host + ":" + std::to_string(e.bind_port) + ", peer " +
         e.peer_host + ":" + std::to_string(e.peer_port);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wheeltwin::runtime;
  Options opt;
  std::string parse_error;
  if (!parse(argc, argv, &opt, &parse_error)) {
    std::fprintf(stderr, "wheeltwin-controller: %s\n%s", parse_error.c_str(), kUsage);
    return 2;
  }
  if (opt.help) {
    std::printf("wheeltwin-controller: the chair's 200 Hz controller runtime\n%s", kUsage);
    return 0;
  }
  if (opt.version) {
    std::printf("wheeltwin-controller %s (build %s), controller library ABI %d (header %d)\n",
                WHEELTWIN_VERSION, WHEELTWIN_BUILD, wt_abi_version(), WT_ABI_VERSION);
    return 0;
  }

  // configuration
  RuntimeConfig cfg;
  try {
    cfg = opt.config.empty() ? parse_config("", "built-in defaults") : load_config(opt.config);
    if (!opt.gains.empty()) apply_gains_file(opt.gains, &cfg);
  } catch (const wheeltwin::input::SetupError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  // the simulated plant only when asked for: a chair left on it would report success
  if (opt.sim && cfg.backend == Backend::kLink) {
    std::fprintf(stderr,
                 "wheeltwin-controller: --sim conflicts with hardware.backend: link of %s\n",
                 cfg.source.c_str());
    return 2;
  }
  if (opt.sim) cfg.backend = Backend::kSim;
  if (cfg.backend == Backend::kSim && !opt.sim && !cfg.backend_explicit) {
    std::fprintf(stderr,
                 "wheeltwin-controller: no hardware backend chosen (%s): the chair's motors would "
                 "not be driven.\n  Set hardware.backend: link in the configuration to drive the "
                 "chair, or pass --sim (or hardware.backend: sim) to run the internal simulated "
                 "plant.\n",
                 cfg.source.c_str());
    return 2;
  }
  ChairController controller;
  if (controller.configure(cfg) != wheeltwin::control::Status::kOk) {
    std::fprintf(stderr, "wheeltwin-controller: the library rejected the configuration\n");
    return 2;
  }

  // link key, host link and hardware backend
  LinkKey key{};
  std::string err;
  if (!cfg.key_file.empty() && !load_key_file(cfg.key_file, &key, &err)) {
    std::fprintf(stderr, "%s: link.key_file = %s\n", cfg.key_file_location.c_str(), err.c_str());
    return 2;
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

  // flight recorder: opened before the loop, written from it without blocking
  if (!opt.log.empty()) cfg.logging.path = opt.log;
  FlightRecorder recorder;
  if (!cfg.logging.path.empty() && !recorder.open(cfg.logging.path, runtime_identity(cfg),
                                                  runtime_channels(), cfg.logging.writer, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }

  // the local reset: console, named pipe, GPIO (never a link frame)
  std::unique_ptr<LocalResetInput> reset_input;
  if (!cfg.local_reset.fifo.empty() || !cfg.local_reset.gpio_value.empty()) {
    reset_input = LocalResetInput::open(cfg.local_reset, &err);
    if (!reset_input) {
      std::fprintf(stderr, "%s: %s\n", opt.config.c_str(), err.c_str());
      return 1;
    }
  }
  if (cfg.local_reset.console) {
    std::thread console([] {
      std::string line;
      while (!g_stop.load() && std::getline(std::cin, line)) {
        if (line == "reset") g_local_reset.store(true);
      }
    });
    console.detach();
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  // real time, then the loop
  const RealtimeSetup rt = setup_realtime(opt.fifo_priority);
  std::fprintf(stderr, "%s", rt.report.c_str());
  // what runs: the configuration, the gains, the backend and the key, named
  std::fprintf(stderr, "wheeltwin-controller %s (build %s), controller library ABI %d\n",
               WHEELTWIN_VERSION, WHEELTWIN_BUILD, wt_abi_version());
  std::fprintf(stderr, "configuration: %s\n",
               opt.config.empty() ? "built-in defaults (no --config)" : cfg.source.c_str());
  std::fprintf(stderr, "law %s, %.0f Hz, gains from %s\n", cfg.law.c_str(), cfg.loop.rate_hz,
               cfg.gains_source.c_str());
  for (std::size_t i = 0; i < cfg.gains.size(); ++i) {
    std::fprintf(stderr, "  %.*s = %.17g\n", static_cast<int>(cfg.gains.name(i).size()),
                 cfg.gains.name(i).data(), cfg.gains.value(i));
  }
  if (cfg.backend == Backend::kLink) {
    std::fprintf(stderr, "backend link: the sub-controller, %s\n",
                 endpoint_text(cfg.chair_link).c_str());
  } else {
    std::fprintf(stderr, "backend sim: the internal simulated plant (%s); no motor is driven\n",
                 opt.sim ? "--sim" : "hardware.backend: sim");
  }
  if (cfg.key_file.empty()) {
    std::fprintf(stderr, "key file: none (host link disabled)\n");
  } else {
    std::fprintf(stderr, "key file: %s (key id %u), host link %s\n", cfg.key_file.c_str(),
                 static_cast<unsigned>(cfg.host_link.session.key_id),
                 endpoint_text(cfg.host_link).c_str());
  }
  std::fprintf(stderr, "%s\n", describe(cfg.local_reset).c_str());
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
        const bool console_reset = g_local_reset.exchange(false);
        const bool input_reset = reset_input && reset_input->poll();
        const bool reset = console_reset || input_reset;
        if (sim != nullptr) {
          sim->inputs().joystick.y() = t > 1.0 ? opt.sim_joystick_y : 0.0;
          sim->inputs().local_reset = reset;
        } else if (reset) {
          static_cast<LinkHardware*>(hw.get())->press_local_reset();
        }
        const bool ok = hw->read(t, &sample);
        const MotionCommand* cmd = host ? host->poll(t) : nullptr;
        last = controller.step(sample, ok, cmd, t, host ? host->reference() : nullptr);
        hw->write(last.actuation);
        if (host && ++k % 10 == 0) host->send_telemetry(t, last, controller);
        if (recorder.is_open()) {
          PeriodRecord r;
          fill_period(controller, last, sample, ok, cmd, &r);
          r.timing = period_timing(t, t_abs, stats);
          recorder.record(r);
        }
      },
      &stats);

  // leave the drive stopped and unpowered, then close the log
  hw->write(Actuation{});
  if (recorder.is_open()) {
    recorder.close();
    std::fprintf(stderr, "flight log: %llu records written, %llu lost%s%s\n",
                 static_cast<unsigned long long>(recorder.writer().records_written()),
                 static_cast<unsigned long long>(recorder.writer().records_lost()),
                 recorder.writer().write_error().empty() ? "" : "; ",
                 recorder.writer().write_error().c_str());
  }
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
