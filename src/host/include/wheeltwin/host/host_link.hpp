// wheeltwin-host's side of the authenticated link: it brings the link up (the handshake in
// both directions, through the runtime's own LinkEndpoint), waits for the chair to run in
// automatic mode, drives it period by period from a DriveSource (a scenario's reference, or
// teleoperation), watches the telemetry and the supervisor's faults, and stops the chair
// (commands of rest until it stands) when asked to or when the source is done.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <string>

#include "wheeltwin/runtime/link_endpoint.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::host {

/// How a host run ended, most serious first in run_host()'s choice.
enum class HostStatus {
  kOk,           ///< Driven as asked (rate limiting only in the start from rest, noted).
  kLimited,      ///< The runtime rate-limited the setpoint (0x100, 0x200) after the start
                 ///< from rest: the path lags the reference.
  kStopped,      ///< The supervisor stopped the chair (e-stop, obstacle, watchdog, ...).
  kRefused,      ///< The chair would not drive: manual mode, latched faults, rejected samples.
  kLinkLost,     ///< Telemetry stopped during the run.
  kNoLink,       ///< The link never came up (unreachable chair, wrong key).
  kInterrupted,  ///< Stopped by the user (SIGINT, SIGTERM) before the source was done.
};

/// "ok", "limited", "stopped", "refused", "link lost", "no link", "interrupted".
const char* to_string(HostStatus s) noexcept;

/// What the host sends in one period.
struct HostMessage {
  std::span<const runtime::ReferencePayload> frames;  ///< Trajectory mode (when not empty).
  runtime::CommandPayload command{};                  ///< Velocity mode (when frames empty).
  bool send = true;                                   ///< False: send nothing this period.
};

/// What drives the chair: asked once per period after the link is up.
class DriveSource {
 public:
  virtual ~DriveSource() = default;
  /// The message for drive time t_s [s] (0 at the first driving period). Never throws.
  virtual HostMessage message(double t_s) noexcept = 0;
  /// The message of message(t_s) went out.
  virtual void sent() noexcept {}
  /// True once the source has nothing more to send (the run then brings the chair to rest).
  virtual bool done(double t_s) const noexcept = 0;
  /// Whether an end by the user (done() via a quit key) counts as a normal end.
  virtual bool user_ends() const noexcept { return false; }
  /// Whether the supervisor's rate limiting is the expected shaping of what is sent (velocity
  /// commands from a keyboard) rather than a departure from it (a reference).
  virtual bool limits_expected() const noexcept { return false; }
  /// True once the source has sent the end of what it drives (a trajectory's final sample):
  /// the runtime's stop to rest may begin.
  virtual bool ending() const noexcept { return false; }
};

/// One period as the host saw it (for its log).
struct HostPeriod {
  double t_s = 0.0;                                      ///< Host clock since run_host() began [s].
  double drive_t_s = 0.0;                                ///< Drive time [s] (NaN before driving).
  int phase = 0;                                         ///< 0 connecting, 1 driving, 2 stopping.
  const HostMessage* message = nullptr;                  ///< What went out (null: nothing).
  bool telemetry_fresh = false;                          ///< A telemetry frame arrived this period.
  const runtime::TelemetryPayload* telemetry = nullptr;  ///< The newest (null: none yet).
  double telemetry_age_s = 0.0;  ///< Since the newest telemetry frame arrived [s].
  const runtime::SessionCounters* counters = nullptr;  ///< The endpoint's link counters.
  bool peer_bound = false;                             ///< The chair's session is bound.
  double wake_late_us = 0.0;                           ///< How late the host's period woke [us].
  std::uint64_t deadline_misses = 0;  ///< The host's periods that overran, before this one.
};

/// Observes every period (the host's log). Never throws.
class PeriodObserver {
 public:
  virtual ~PeriodObserver() = default;
  virtual void observe(const HostPeriod& p) noexcept = 0;
};

/// Settings of a host run.
struct HostOptions {
  double rate_hz = 200.0;          ///< The runtime's loop rate: one message a period.
  double connect_timeout_s = 5.0;  ///< The chair must run in automatic within this [s].
  double link_timeout_s = 0.5;     ///< No telemetry for this long: the link is lost [s].
  double stop_timeout_s = 5.0;     ///< Waiting for the chair to stand, at most [s].
  double rest_speed_mps = 0.01;    ///< |v| and |setpoint| below this: the chair stands.
  std::string chair_label;         ///< "host:port" of the chair, for messages.
};

/// How a host run went.
struct HostOutcome {
  HostStatus status = HostStatus::kOk;
  std::string cause;                    ///< Why, when not ok: faults by name, what failed.
  std::string note;                     ///< What was expected but is worth saying (start ramp).
  std::uint32_t faults_seen = 0;        ///< Every SafetyFault bit seen while driving.
  std::uint64_t periods = 0;            ///< Periods of the run (all phases).
  std::uint64_t telemetry_frames = 0;   ///< Telemetry frames accepted.
  std::uint64_t messages_sent = 0;      ///< Frames sent (commands and references).
  double connect_s = 0.0;               ///< From the start to driving [s].
  double drive_s = 0.0;                 ///< Driving time [s].
  double max_telemetry_gap_s = 0.0;     ///< Longest gap between telemetry frames while driving.
  runtime::SessionCounters counters{};  ///< The endpoint's link counters at the end.
};

/// Runs the host over link until the source is done and the chair stands, the user stops
/// (stop set: commands of rest until the chair stands; a second signal is not needed, the
/// runtime's watchdog stops the chair if the host vanishes), or the link fails.
HostOutcome run_host(runtime::LinkEndpoint& link, DriveSource& source, const HostOptions& options,
                     const std::atomic<bool>& stop, PeriodObserver* observer);

/// Exit status for s: 0 ok; 1 limited, stopped or refused; 3 link lost or no link;
/// 4 interrupted.
int exit_code(HostStatus s) noexcept;

}  // namespace wheeltwin::host
