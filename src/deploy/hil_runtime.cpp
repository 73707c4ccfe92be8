#include "wheeltwin/deploy/hil_runtime.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sodium.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "wheeltwin/common/temp_file.hpp"
#include "wheeltwin/deploy/config_writer.hpp"
#include "wheeltwin/deploy/sil_runtime.hpp"
#include "wheeltwin/runtime/link_hardware.hpp"
#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::deploy {
namespace {

namespace fs = std::filesystem;
using runtime::monotonic_ns;

bool executable(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

void nap_ns(long ns) noexcept {
  const timespec ts{0, ns};
  ::nanosleep(&ts, nullptr);
}

// a loopback UDP port that was free a moment ago (the controller binds it next)
bool free_udp_port(std::uint16_t* port, std::string* error) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = 0;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0;
  if (!ok) *error = std::string("HIL: no free loopback UDP port: ") + std::strerror(errno);
  if (fd >= 0) ::close(fd);
  *port = ntohs(a.sin_port);
  return ok;
}

// 32 random bytes as 64 hex characters in a new file of mode 0600
bool write_key_file(const fs::path& path, std::string* error) {
  unsigned char key[runtime::kKeyBytes];
  randombytes_buf(key, sizeof key);
  char hex[2 * runtime::kKeyBytes + 2];
  sodium_bin2hex(hex, sizeof hex, key, sizeof key);
  sodium_memzero(key, sizeof key);
  const std::size_t n = std::strlen(hex);
  hex[n] = '\n';
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const bool ok =
      fd >= 0 && ::fchmod(fd, 0600) == 0 && ::write(fd, hex, n + 1) == static_cast<ssize_t>(n + 1);
  if (!ok) *error = path.string() + ": cannot write the link key: " + std::strerror(errno);
  if (fd >= 0) ::close(fd);
  sodium_memzero(hex, sizeof hex);
  return ok;
}

double seconds_since(std::int64_t t0_ns) noexcept {
  return static_cast<double>(monotonic_ns() - t0_ns) * 1e-9;
}

}  // namespace

fs::path find_controller_binary(const fs::path& hint, std::string* searched) {
  searched->clear();
  auto tried = [searched](const fs::path& p) {
    *searched += (searched->empty() ? "" : ", ") + p.string();
  };
  if (!hint.empty()) {
    tried(hint);
    return executable(hint) ? hint : fs::path();
  }
  if (const char* env = std::getenv("WHEELTWIN_CONTROLLER")) {
    tried(std::string("$WHEELTWIN_CONTROLLER=") + env);
    return executable(env) ? fs::path(env) : fs::path();
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path sibling = self.parent_path() / "wheeltwin-controller";
    tried(sibling);
    if (executable(sibling)) return sibling;
  }
#ifdef WHEELTWIN_CONTROLLER_BUILD_PATH
  tried(WHEELTWIN_CONTROLLER_BUILD_PATH);
  if (executable(WHEELTWIN_CONTROLLER_BUILD_PATH)) return WHEELTWIN_CONTROLLER_BUILD_PATH;
#endif
  return {};
}

std::unique_ptr<HilRuntime> HilRuntime::launch(const runtime::RuntimeConfig& config,
                                               double run_duration_s, const HilOptions& options,
                                               std::string* error) {
  std::unique_ptr<HilRuntime> h(new HilRuntime());
  h->options_ = options;
  h->period_ns_ = static_cast<std::int64_t>(1e9 / config.loop.rate_hz);
  if (!runtime::ensure_sodium()) {
    *error = "HIL: libsodium cannot be initialised";
    return nullptr;
  }

  // the controller binary first: the commonest failure, and the clearest message
  std::string searched;
  const fs::path binary = find_controller_binary(options.controller_binary, &searched);
  if (binary.empty()) {
    *error = "HIL: wheeltwin-controller not found (looked at " + searched +
             "); build it (cmake --build build --target wheeltwin-controller) or set "
             "WHEELTWIN_CONTROLLER";
    return nullptr;
  }

  if (options.external_host && options.controller_config.empty() && config.key_file.empty()) {
    *error =
        "HIL: an external host needs the link key it holds: the configuration's "
        "link.key_file is not set";
    return nullptr;
  }

  // a private folder for the controller's log and, unless the chair's own file is taken,
  // the generated link key (0600) and configuration
  std::string tmpl = (fs::temp_directory_path() / "wheeltwin-hil-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    *error = "HIL: cannot create a temporary folder: " + std::string(std::strerror(errno));
    return nullptr;
  }
  h->dir_ = tmpl;
  fs::path config_file;
  const bool ready = options.controller_config.empty()
                         ? h->generate_config(config, &config_file, error)
                         : h->take_config(options.controller_config, error);
  if (!ready) return nullptr;
  if (config_file.empty()) config_file = options.controller_config;

  // the controller, bounded in time even if the twin were to vanish without a signal
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.3f",
                run_duration_s + options.connect_timeout_s + 30.0);
  std::vector<std::string> args = {"--config", config_file.string(), "--duration", duration};
  if (!options.runtime_log.empty()) {
    args.push_back("--log");
    args.push_back(options.runtime_log.string());
  }
  h->child_ = common::ChildProcess::spawn(binary, args,
                                          {h->dir_ / "controller.log", false, true, {}}, *error);
  if (!h->child_) {
    *error = "HIL: cannot start wheeltwin-controller: " + *error;
    return nullptr;
  }
  return h;
}

// a fresh key and a loopback configuration on free ports, the twin's endpoints opened
bool HilRuntime::generate_config(const runtime::RuntimeConfig& config, fs::path* config_file,
                                 std::string* error) {
  // an external host holds the configuration's key and talks to its link.host addresses
  const bool external = options_.external_host;
  const fs::path key_file = external ? fs::path(config.key_file) : dir_ / "link.key";
  if (!external && !write_key_file(key_file, error)) return false;
  runtime::LinkKey key{};
  if (!runtime::load_key_file(key_file.string(), &key, error)) return false;

  // ports: the controller's two picked free, the twin's bound by the kernel
  std::uint16_t ctl_host = 0, ctl_chair = 0;
  if (!free_udp_port(&ctl_host, error) || !free_udp_port(&ctl_chair, error)) return false;
  runtime::EndpointConfig twin_chair;
  twin_chair.peer_port = ctl_chair;
  twin_chair.session = config.chair_link.session;
  runtime::EndpointConfig twin_host;
  twin_host.peer_port = ctl_host;
  twin_host.session = config.host_link.session;
  chair_ = runtime::LinkEndpoint::open(twin_chair, key, error);
  if (!chair_) return false;
  if (!external) host_ = runtime::LinkEndpoint::open(twin_host, key, error);
  sodium_memzero(key.data(), key.size());
  if (!host_ && !external) return false;

  runtime::RuntimeConfig c = config;
  c.backend = runtime::Backend::kLink;
  c.key_file = key_file.string();
  if (!external) {
    c.host_link.bind_host = c.host_link.peer_host = "127.0.0.1";
    c.host_link.bind_port = ctl_host;
    c.host_link.peer_port = host_->bound_port();
  }
  c.chair_link.bind_host = c.chair_link.peer_host = "127.0.0.1";
  c.chair_link.bind_port = ctl_chair;
  c.chair_link.peer_port = chair_->bound_port();
  *config_file = dir_ / "chair.yaml";
  {
    std::ofstream f(*config_file);
    f << config_yaml(c);
    if (!f) {
      *error = config_file->string() + ": cannot write the HIL configuration";
      return false;
    }
  }
  return true;
}

// the chair's own file: the link backend, its key, its addresses; the twin's endpoints opened
bool HilRuntime::take_config(const fs::path& file, std::string* error) {
  runtime::RuntimeConfig c;
  try {
    c = runtime::load_config(file.string());
  } catch (const input::SetupError& e) {
    *error = std::string("HIL: ") + e.what();
    return false;
  }
  if (c.backend != runtime::Backend::kLink) {
    *error = "HIL: " + file.string() +
             ": hardware.backend is sim; the twin plays the sub-controller only of a link backend";
    return false;
  }
  if (c.key_file.empty()) {
    *error = "HIL: " + file.string() + ": link.key_file is not set (the host link needs it)";
    return false;
  }
  runtime::LinkKey key{};
  if (!runtime::load_key_file(c.key_file, &key, error)) {
    *error = "HIL: " + *error;
    return false;
  }

  // the twin where the file puts the sub-controller and the host: at the peer addresses
  auto twin_side = [](const runtime::EndpointConfig& e) {
    runtime::EndpointConfig t;
    t.bind_host = e.peer_host;
    t.bind_port = e.peer_port;
    t.peer_host = e.bind_host;
    t.peer_port = e.bind_port;
    t.session = e.session;
    return t;
  };
  chair_ = runtime::LinkEndpoint::open(twin_side(c.chair_link), key, error);
  if (chair_ && !options_.external_host)
    host_ = runtime::LinkEndpoint::open(twin_side(c.host_link), key, error);
  sodium_memzero(key.data(), key.size());
  if (!chair_ || (!host_ && !options_.external_host)) {
    *error = "HIL: " + file.string() + ": the twin's side of the link: " + *error;
    return false;
  }
  return true;
}

HilRuntime::~HilRuntime() {
  restore_scheduling();
  if (child_) child_->stop(options_.stop_grace_s);
  if (!dir_.empty()) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

void HilRuntime::restore_scheduling() noexcept {
  if (!sched_changed_) return;
  sched_param p{};
  p.sched_priority = old_priority_;
  pthread_setschedparam(pthread_self(), old_policy_, &p);
  sched_changed_ = false;
}

std::string HilRuntime::stop_controller() {
  restore_scheduling();
  if (!child_) return "not started";
  child_->stop(options_.stop_grace_s);
  return "wheeltwin-controller " + child_->exit_description() +
         "; its output: " + common::tail_lines(dir_ / "controller.log", 6);
}

std::string HilRuntime::failure(const std::string& what) const {
  return "HIL: " + what +
         "; wheeltwin-controller output: " + common::tail_lines(dir_ / "controller.log", 6);
}

void HilRuntime::drain() noexcept {
  runtime::Frame f;
  runtime::OpenResult r{};
  // host side: telemetry, and the handshakes of the command link
  for (int i = 0; host_ && i < 64 && host_->receive(&f, &r); ++i) {
    runtime::TelemetryPayload p;
    if (r == runtime::OpenResult::kData && runtime::decode_payload(f, &p)) {
      telemetry_ = p;
      have_telemetry_ = true;
      ++telemetry_seen_;
    }
  }
  // chair side: one actuation frame per controller tick, in order; a full queue drops its
  // oldest
  for (int i = 0; i < 64 && chair_->receive(&f, &r); ++i) {
    runtime::ActuationPayload p;
    if (r != runtime::OpenResult::kData || !runtime::decode_payload(f, &p)) continue;
    ++stats_.actuation_frames;
    drive_enabled_frames_ = p.drive_enable ? drive_enabled_frames_ + 1 : 0;
    if (queue_size_ == kQueue) {
      queue_head_ = (queue_head_ + 1) % kQueue;
      --queue_size_;
      ++stats_.dropped_frames;
    }
    queue_[(queue_head_ + queue_size_) % kQueue] = p;
    ++queue_size_;
  }
}

bool HilRuntime::start(const runtime::SensorSample& at_rest, std::string* error) {
  // until the controller runs in automatic mode: the chair at rest, the host commanding rest
  const runtime::SensorPayload rest = runtime::to_payload(at_rest);
  const runtime::CommandPayload stand_still{0.0, 0.0};

  // the twin is the chair's I/O now: real-time scheduling where permitted, as the
  // sub-controller would have (restored when the run ends)
  sched_param old{};
  if (options_.fifo_priority > 0 &&
      pthread_getschedparam(pthread_self(), &old_policy_, &old) == 0) {
    old_priority_ = old.sched_priority;
    sched_param p{};
    p.sched_priority = options_.fifo_priority;
    sched_changed_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }
  const std::int64_t t0 = monotonic_ns();
  std::int64_t last_send = t0 - 1000000000LL;
  const std::int64_t period_ns = period_ns_;
  bool ready = false;
  for (;;) {
    if (!child_->running()) {
      *error = failure("wheeltwin-controller " + child_->exit_description() + " during start-up");
      return false;
    }
    if (seconds_since(t0) > options_.connect_timeout_s) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "wheeltwin-controller did not reach automatic running within %.1f s (chair "
                    "link bound: %s, host link bound: %s, telemetry %s, faults 0x%x)",
                    options_.connect_timeout_s, chair_->session().bound() ? "yes" : "no",
                    !host_                     ? "external"
                    : host_->session().bound() ? "yes"
                                               : "no",
                    have_telemetry_ ? "received" : "none",
                    have_telemetry_ ? telemetry_.faults : 0u);
      *error = failure(buf);
      stop_controller();
      return false;
    }
    drain();
    const bool tick = queue_size_ > 0;
    queue_size_ = 0;
    if (options_.external_host) {
      ready = drive_enabled_frames_ >= HilOptions::kStartupFrames;
    } else if (have_telemetry_) {
      runtime::SafetyOutput s;
      s.mode = telemetry_.mode == 1 ? runtime::Mode::kAutomatic : runtime::Mode::kManual;
      s.drive_enable = telemetry_.drive_enabled == 1;
      s.faults = telemetry_.faults;
      ready = running_automatic(s);
    }
    // running, and a tick just passed: the run starts with the next tick
    if (ready && tick) break;
    if (tick || monotonic_ns() - last_send > period_ns) {
      chair_->send(rest);
      if (host_) host_->send(stand_still);
      last_send = monotonic_ns();
    }
    nap_ns(100000);
  }
  stats_ = HilStats{};
  stats_.connect_s = seconds_since(t0);
  stats_.fifo = sched_changed_;
  last_sample_ns_ = monotonic_ns();
  telemetry_seen_ = 0;
  queue_size_ = 0;
  return true;
}

control::Status HilRuntime::exchange(double, const runtime::SensorSample& sample, bool sample_ok,
                                     const runtime::MotionCommand& command,
                                     std::span<const runtime::ReferencePayload> reference,
                                     bool command_sent, runtime::Actuation* out,
                                     const char** abort_cause) noexcept {
  // this period's frames, then the controller's next tick answers
  if (sample_ok) {
    chair_->send(runtime::to_payload(sample));
    const std::int64_t now = monotonic_ns();
    const double gap_s = static_cast<double>(now - last_sample_ns_) * 1e-9;
    if (gap_s > stats_.max_sample_gap_s) stats_.max_sample_gap_s = gap_s;
    if (now - last_sample_ns_ > 2 * period_ns_) stats_.realtime = false;
    last_sample_ns_ = now;
  }
  if (!host_) {
    // an external host commands the controller
  } else if (command_sent && reference.empty()) {
    host_->send(runtime::CommandPayload{command.v_mps, command.w_radps});
  } else if (command_sent) {
    for (const runtime::ReferencePayload& p : reference) host_->send(p);
  }
  ++stats_.periods;

  // a frame already waiting was computed before this sample arrived: use it, and catch up
  drain();
  if (queue_size_ > 0) {
    ++stats_.stale_periods;
    stats_.realtime = false;
  }
  const std::int64_t t0 = monotonic_ns();
  const auto timeout_ns = static_cast<std::int64_t>(options_.actuation_timeout_s * 1e9);
  for (long spin = 0; queue_size_ == 0; ++spin) {
    if (monotonic_ns() - t0 > timeout_ns) {
      *abort_cause = "HIL: no actuation frame from wheeltwin-controller within the timeout";
      break;
    }
    if (spin % 256 == 255 && !child_->running()) {
      *abort_cause = "HIL: wheeltwin-controller exited during the run";
      break;
    }
    nap_ns(20000);
    drain();
  }
  const double waited = seconds_since(t0);
  if (waited > stats_.max_wait_s) stats_.max_wait_s = waited;
  stats_.telemetry_frames = telemetry_seen_;
  if (queue_size_ == 0) {
    *out = runtime::Actuation{};
    return control::Status::kOk;
  }
  const runtime::ActuationPayload a = queue_[queue_head_];
  queue_head_ = (queue_head_ + 1) % kQueue;
  --queue_size_;
  out->pwm << a.pwm[0], a.pwm[1];
  out->drive_enable = a.drive_enable;
  return have_telemetry_ ? static_cast<control::Status>(telemetry_.control_status)
                         : control::Status::kOk;
}

}  // namespace wheeltwin::deploy
