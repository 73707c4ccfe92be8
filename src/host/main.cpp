// wheeltwin-host: drives a chair over the authenticated link, from a scenario's reference
// (the same YAML the twin runs; trajectory mode) or from the keyboard (velocity mode), and
// logs the host's side. The chair is a wheeltwin-controller: on the chair, or against the
// twin's HIL side (`wheeltwin run --deploy hil --external-host`). MuJoCo-free.
#include <sodium.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "wheeltwin/host/host_link.hpp"
#include "wheeltwin/host/host_log.hpp"
#include "wheeltwin/host/scenario_plan.hpp"
#include "wheeltwin/host/teleop.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/runtime/strict_number.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace {

using namespace wheeltwin;

std::atomic<bool> g_stop{false};

void on_signal(int) {
  g_stop.store(true);
}

constexpr int kExitBadInput = 2;

constexpr const char* kUsage =
    "usage: wheeltwin-host --config FILE (--scenario FILE | --teleop) [--key FILE]\n"
    "         [--chair HOST:PORT] [--bind HOST:PORT] [--log FILE|DIR] [--connect-timeout S]\n"
    "         [--link-timeout S] [--speed M/S] [--yaw-rate RAD/S] [--deadman S] [--quiet]\n"
    "  --config FILE        the chair's runtime configuration (chair/config/chair.yaml): "
    "its\n"
    "                       link.host addresses, link.key_file, key id, loop rate, limits\n"
    "  --scenario FILE      stream this scenario's reference (trajectory mode)\n"
    "  --teleop             drive from the keyboard (velocity mode): arrows or WASD, space\n"
    "                       stops, + and - scale the speeds, q quits; a key holds for\n"
    "                       --deadman S; stdin that is not a terminal is read as scripted keys\n"
    "  --key FILE           the link key (default: the configuration's link.key_file)\n"
    "  --chair HOST:PORT    the runtime's host-link address (default: link.host.bind_*)\n"
    "  --bind HOST:PORT     this host's address (default: link.host.peer_*)\n"
    "  --log FILE|DIR       the host's side of the run in the flight-log format\n"
    "  --connect-timeout S  the chair must run in automatic within S seconds (default 5)\n"
    "  --link-timeout S     no telemetry for S seconds is a lost link (default 0.5)\n"
    "  --speed M/S          teleop forward speed (default 0.5; backward half of it)\n"
    "  --yaw-rate RAD/S     teleop turn rate (default 0.6)\n"
    "  --deadman S          teleop: a key's command holds this long (default 0.6)\n"
    "  --quiet              print only the status line and errors\n"
    "Ctrl-C (SIGINT, SIGTERM) stops the chair: commands of rest until it stands.\n"
    "exit codes: 0 ok; 1 limited, stopped or refused; 2 bad input; 3 no link or link lost;\n"
    "  4 interrupted\n";

struct Options {
  std::string config, scenario, key, chair, bind, log;
  bool teleop = false, quiet = false, help = false;
  double connect_timeout_s = 5.0, link_timeout_s = 0.5;
  host::TeleopParams teleop_params{};
};

bool parse(int argc, char** argv, Options* o, std::string* error) {
  struct Flag {
    const char* name;
    bool* to;
  };
  struct Text {
    const char* name;
    std::string* to;
  };
  struct Number {
    const char* name;
    double lo, hi;
    double* to;
  };
  const Flag flags[] = {{"--help", &o->help},
                        {"-h", &o->help},
                        {"--teleop", &o->teleop},
                        {"--quiet", &o->quiet},
                        {"-q", &o->quiet}};
  const Text texts[] = {{"--config", &o->config}, {"--scenario", &o->scenario}, {"--key", &o->key},
                        {"--chair", &o->chair},   {"--bind", &o->bind},         {"--log", &o->log}};
  const Number numbers[] = {{"--connect-timeout", 0.1, 600.0, &o->connect_timeout_s},
                            {"--link-timeout", 0.05, 60.0, &o->link_timeout_s},
                            {"--speed", 0.0, 10.0, &o->teleop_params.speed_mps},
                            {"--yaw-rate", 0.0, 10.0, &o->teleop_params.yaw_rate_radps},
                            {"--deadman", 0.05, 10.0, &o->teleop_params.deadman_s}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    bool known = false;
    for (const Flag& f : flags) {
      if (a == f.name) *f.to = known = true;
    }
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    for (const Text& t : texts) {
      if (a != t.name) continue;
      if (v == nullptr)
        *error = a + ": needs a value";
      else
        *t.to = v;
      known = true;
      ++i;
    }
    for (const Number& n : numbers) {
      if (a != n.name) continue;
      char rule[64];
      std::snprintf(rule, sizeof rule, ": must be a number in [%g, %g]", n.lo, n.hi);
      if (v == nullptr)
        *error = a + ": needs a value";
      else if (!runtime::strict_number(v, n.lo, n.hi, n.to))
        *error = a + " " + v + rule;
      known = true;
      ++i;
    }
    if (!known) *error = a + ": unknown option";
    if (!error->empty()) return false;
  }
  if (o->help) return true;
  if (o->config.empty())
    *error = "--config FILE is required (the chair's configuration)";
  else if (o->scenario.empty() == !o->teleop)
    *error = "give exactly one of --scenario FILE and --teleop";
  return error->empty();
}

// "host:port" into e's host and port
bool address(const std::string& text, const char* what, std::string* host, std::uint16_t* port,
             std::string* error) {
  const auto colon = text.rfind(':');
  double p = 0.0;
  if (colon == std::string::npos || colon == 0 ||
      !runtime::strict_number(text.c_str() + colon + 1, 1.0, 65535.0, &p) || p != std::floor(p)) {
    *error = std::string(what) + " " + text + ": must be IPV4:PORT, e.g. 192.168.10.1:47810";
    return false;
  }
  *host = text.substr(0, colon);
  *port = static_cast<std::uint16_t>(p);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::string error;
  if (!parse(argc, argv, &opt, &error)) {
    std::fprintf(stderr, "wheeltwin-host: %s\n%s", error.c_str(), kUsage);
    return kExitBadInput;
  }
  if (opt.help) {
    std::fputs(kUsage, stdout);
    return 0;
  }

  // the chair's configuration, the key, and what to drive: located errors, exit 2
  runtime::RuntimeConfig config;
  std::optional<host::ScenarioPlan> plan;
  runtime::LinkKey key{};
  std::string scenario_text;
  try {
    config = runtime::load_config(opt.config);
    if (!opt.scenario.empty()) {
      const scenario::Scenario s = scenario::load_scenario(opt.scenario);
      plan.emplace(host::plan_scenario(s, config.safety));
      if (s.controller.rate_hz != config.loop.rate_hz) {
        std::fprintf(stderr,
                     "wheeltwin-host: note: %s runs its controller at %g Hz, the chair at %g Hz "
                     "(%s): the reference is streamed at the chair's rate\n",
                     opt.scenario.c_str(), s.controller.rate_hz, config.loop.rate_hz,
                     opt.config.c_str());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wheeltwin-host: %s\n", e.what());
    return kExitBadInput;
  }
  const std::string key_file = opt.key.empty() ? config.key_file : opt.key;
  if (key_file.empty()) {
    std::fprintf(stderr, "wheeltwin-host: %s: link.key_file is not set; give --key FILE\n",
                 opt.config.c_str());
    return kExitBadInput;
  }
  if (!runtime::ensure_sodium()) {
    std::fprintf(stderr, "wheeltwin-host: libsodium cannot be initialised\n");
    return 3;
  }
  if (!runtime::load_key_file(key_file, &key, &error)) {
    std::fprintf(stderr, "wheeltwin-host: %s\n", error.c_str());
    return kExitBadInput;
  }

  // the host's end of link.host: it binds where the chair sends, and sends where it listens
  runtime::EndpointConfig ec;
  ec.bind_host = config.host_link.peer_host;
  ec.bind_port = config.host_link.peer_port;
  ec.peer_host = config.host_link.bind_host;
  ec.peer_port = config.host_link.bind_port;
  ec.session = config.host_link.session;
  if ((!opt.chair.empty() &&
       !address(opt.chair, "--chair", &ec.peer_host, &ec.peer_port, &error)) ||
      (!opt.bind.empty() && !address(opt.bind, "--bind", &ec.bind_host, &ec.bind_port, &error))) {
    std::fprintf(stderr, "wheeltwin-host: %s\n", error.c_str());
    return kExitBadInput;
  }
  const std::string chair = ec.peer_host + ":" + std::to_string(ec.peer_port);
  auto link = runtime::LinkEndpoint::open(ec, key, &error);
  sodium_memzero(key.data(), key.size());
  if (!link) {
    std::fprintf(stderr, "wheeltwin-host: cannot open %s:%u: %s\n", ec.bind_host.c_str(),
                 ec.bind_port, error.c_str());
    return 3;
  }

  // the host's log: its configuration and what it drove in the header
  host::HostLog log;
  if (!opt.log.empty()) {
    runtime::LogIdentity id = runtime::runtime_identity(config);
    id.source = "host";
    id.extra.push_back({"chair", chair});
    id.extra.push_back({"mode", plan ? "trajectory" : "teleop"});
    if (plan) {
      id.extra.push_back({"scenario_file", opt.scenario});
      id.extra.push_back({"scenario_name", plan->name});
    }
    if (!log.open(opt.log, runtime::header_meta(id), &error)) {
      std::fprintf(stderr, "wheeltwin-host: %s\n", error.c_str());
      return 3;
    }
  }

  std::unique_ptr<host::DriveSource> source;
  if (plan) {
    source = std::make_unique<host::ScenarioSource>(*plan, 1.0 / config.loop.rate_hz);
  } else {
    source = std::make_unique<host::TeleopSource>(STDIN_FILENO, opt.teleop_params);
  }
  host::HostOptions ho;
  ho.rate_hz = config.loop.rate_hz;
  ho.connect_timeout_s = opt.connect_timeout_s;
  ho.link_timeout_s = opt.link_timeout_s;
  ho.chair_label = chair;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!opt.quiet) {
    char what[160];
    if (plan)
      std::snprintf(what, sizeof what, "streaming %s (%g s)", plan->name.c_str(), plan->duration_s);
    else
      std::snprintf(what, sizeof what, "teleoperation (arrows/WASD, space stop, q quit)");
    std::fprintf(stderr, "wheeltwin-host: %s to %s (listening on %s:%u), %g Hz\n", what,
                 chair.c_str(), ec.bind_host.c_str(), link->bound_port(), ho.rate_hz);
  }
  const host::HostOutcome r =
      host::run_host(*link, *source, ho, g_stop, opt.log.empty() ? nullptr : &log);
  source.reset();  // the terminal back to normal before printing
  const std::string log_line = log.close();

  std::printf(
      "wheeltwin-host: %s%s%s | connect %.2f s, drove %.2f s, %llu periods, %llu frames sent, "
      "%llu telemetry frames (longest gap %.0f ms), link: %llu accepted, %llu rejected "
      "(auth %llu)\n",
      host::to_string(r.status), r.cause.empty() ? "" : ": ", r.cause.c_str(), r.connect_s,
      r.drive_s, static_cast<unsigned long long>(r.periods),
      static_cast<unsigned long long>(r.messages_sent),
      static_cast<unsigned long long>(r.telemetry_frames), r.max_telemetry_gap_s * 1e3,
      static_cast<unsigned long long>(r.counters.accepted),
      static_cast<unsigned long long>(r.counters.rejected_parse + r.counters.rejected_unbound +
                                      r.counters.rejected_replay + r.counters.rejected_stale +
                                      r.counters.rejected_challenge),
      static_cast<unsigned long long>(r.counters.rejected_parse));
  if (!r.note.empty()) std::printf("  %s\n", r.note.c_str());
  if (!log_line.empty() && !opt.quiet) std::printf("  %s\n", log_line.c_str());
  return host::exit_code(r.status);
}
