#include "wheeltwin/host/host_link.hpp"

#include <cmath>
#include <cstdio>

#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::host {

namespace {

using namespace runtime;

// rate limiting of the setpoint only: the chair still drives, behind the path
constexpr std::uint32_t kLimitBits = kFaultAccelClipped | kFaultYawAccelClipped;
// the chair would not drive what was sent
constexpr std::uint32_t kRefuseBits = kFaultCommandRange;

// seconds as short text: "1.5 s"
std::string secs(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

std::string names_of(std::uint32_t bits) {
  std::string s;
  for (int i = 0; i < 32; ++i) {
    const std::uint32_t b = 1u << i;
    if ((bits & b) == 0) continue;
    char hex[16];
    std::snprintf(hex, sizeof hex, " (0x%x)", b);
    s += (s.empty() ? "" : ", ") + std::string(fault_name(b)) + hex;
  }
  return s.empty() ? "none" : s;
}

// the chair runs in automatic mode with drive power on and nothing in the way
bool ready(const TelemetryPayload& t) noexcept {
  return t.mode == 1 && t.drive_enabled == 1 && (t.faults & ~kLimitBits) == 0;
}

}  // namespace

const char* to_string(HostStatus s) noexcept {
  switch (s) {
    case HostStatus::kOk:
      return "ok";
    case HostStatus::kLimited:
      return "limited";
    case HostStatus::kStopped:
      return "stopped";
    case HostStatus::kRefused:
      return "refused";
    case HostStatus::kLinkLost:
      return "link lost";
    case HostStatus::kNoLink:
      return "no link";
    case HostStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

int exit_code(HostStatus s) noexcept {
  switch (s) {
    case HostStatus::kOk:
      return 0;
    case HostStatus::kLimited:
    case HostStatus::kStopped:
    case HostStatus::kRefused:
      return 1;
    case HostStatus::kLinkLost:
    case HostStatus::kNoLink:
      return 3;
    case HostStatus::kInterrupted:
      return 4;
  }
  return 3;
}

HostOutcome run_host(LinkEndpoint& link, DriveSource& source, const HostOptions& options,
                     const std::atomic<bool>& stop, PeriodObserver* observer) {
  HostOutcome out;
  const double period_s = 1.0 / options.rate_hz;
  const std::int64_t t0_ns = monotonic_ns();
  auto since = [](std::int64_t from_ns) {
    return static_cast<double>(monotonic_ns() - from_ns) * 1e-9;
  };

  TelemetryPayload telemetry{};
  bool have_telemetry = false;
  std::int64_t telemetry_ns = 0;
  int phase = 0;  // 0 connecting, 1 driving, 2 stopping
  std::int64_t drive_t0_ns = 0;
  std::int64_t stop_t0_ns = 0;
  double rest_since_s = NAN;  // stopping: since when the chair stands
  bool interrupted = false;
  bool source_done = false;
  bool manual_seen = false;  // the mode switch went to manual while driving
  // rate limiting: in the start from rest (until the first telemetry without it), or later
  bool start_ramp_done = false;
  double start_ramp_s = 0.0;
  bool limited_later = false;
  bool end_ramp = false;  // rate limited while stopping after the trajectory's end
  auto watch_limits = [&](double drive_t) {
    const bool lim = (telemetry.faults & kLimitBits) != 0;
    if (lim && !start_ramp_done) start_ramp_s = drive_t;
    if (!lim && drive_t > 0.05) start_ramp_done = true;
    if (lim && start_ramp_done) limited_later = true;
  };
  std::atomic<bool> finished{false};
  const HostMessage rest{{}, CommandPayload{0.0, 0.0}, true};

  auto finish = [&](HostStatus s, std::string cause) {
    out.status = s;
    out.cause = std::move(cause);
    finished.store(true);
  };

  LoopStats stats;
  auto step = [&](double) {
    // the chair's telemetry (and the handshakes, answered inside receive())
    bool fresh = false;
    Frame f;
    OpenResult r{};
    for (int i = 0; i < 64 && link.receive(&f, &r); ++i) {
      TelemetryPayload p;
      if (r == OpenResult::kData && decode_payload(f, &p)) {
        const std::int64_t now = monotonic_ns();
        if (have_telemetry && phase == 1) {
          const double gap = static_cast<double>(now - telemetry_ns) * 1e-9;
          if (gap > out.max_telemetry_gap_s) out.max_telemetry_gap_s = gap;
        }
        telemetry = p;
        telemetry_ns = now;
        have_telemetry = fresh = true;
        ++out.telemetry_frames;
      }
    }
    const double t = since(t0_ns);
    const double age =
        have_telemetry ? static_cast<double>(monotonic_ns() - telemetry_ns) * 1e-9 : t;
    if (stop.load() && !interrupted && phase != 2) {
      interrupted = true;
      phase = 2;
      stop_t0_ns = monotonic_ns();
    }

    // this period's message
    const HostMessage* msg = nullptr;
    HostMessage m;
    if (phase == 0) {
      // rest commands bring up both directions of the link and feed the watchdog
      msg = &rest;
      if (have_telemetry && ready(telemetry)) {
        phase = 1;
        drive_t0_ns = monotonic_ns();
        out.connect_s = t;
      } else if (t > options.connect_timeout_s) {
        const SessionCounters& c = link.session().counters();
        if (!have_telemetry && c.rejected_parse > 0) {
          finish(HostStatus::kNoLink,
                 std::to_string(c.rejected_parse) + " frames from " + options.chair_label +
                     " failed authentication: the key file is not the chair's (link.key_file), "
                     "or link.key_id differs");
        } else if (!have_telemetry) {
          char buf[256];
          std::snprintf(
              buf, sizeof buf,
              "no telemetry from %s within %.1f s (%s): is wheeltwin-controller "
              "running there, and is its link.host peer this host's address?",
              options.chair_label.c_str(), options.connect_timeout_s,
              link.session().bound() ? "its session bound, no data" : "no answer to the handshake");
          finish(HostStatus::kNoLink, buf);
        } else {
          std::string why = telemetry.mode != 1 ? "the mode switch is in manual" : "";
          if ((telemetry.faults & ~kLimitBits) != 0)
            why += (why.empty() ? "" : "; ") + std::string("faults ") +
                   names_of(telemetry.faults & ~kLimitBits);
          if (why.empty()) why = "drive power is off";
          finish(HostStatus::kRefused, "the chair did not become ready to drive within " +
                                           secs(options.connect_timeout_s) + ": " + why);
        }
        msg = nullptr;
      }
    }
    const double drive_t = phase >= 1 && drive_t0_ns != 0 ? since(drive_t0_ns) : NAN;
    if (phase == 1) {
      if (age > options.link_timeout_s) {
        finish(HostStatus::kLinkLost,
               "no telemetry from " + options.chair_label + " for " + secs(age));
      } else {
        out.faults_seen |= telemetry.faults;
        manual_seen = manual_seen || telemetry.mode != 1;
        // once the final sample is out, rate limiting is the stop at the trajectory's end
        if (fresh && source.ending() && (telemetry.faults & kLimitBits) != 0)
          end_ramp = true;
        else if (fresh)
          watch_limits(drive_t);
        m = source.message(drive_t);
        msg = &m;
        if (source.done(drive_t)) {
          source_done = true;
          phase = 2;
          stop_t0_ns = monotonic_ns();
        }
      }
    }
    if (phase == 2) {
      // a trajectory's final sample holds the chair where it ends (no watchdog once ended);
      // otherwise commands of rest, which the supervisor ramps down at its limits
      if (source_done && !source.user_ends() && !interrupted) {
        out.faults_seen |= telemetry.faults & ~kLimitBits;
        // the stop after the trajectory's end: rate limiting there is the stop ramp
        if (fresh && (telemetry.faults & kLimitBits) != 0) end_ramp = true;
        m = source.message(drive_t);
        msg = &m;
      } else {
        msg = &rest;
      }
      const bool at_rest = have_telemetry && std::abs(telemetry.v_mps) < options.rest_speed_mps &&
                           std::abs(telemetry.setpoint_v_mps) < options.rest_speed_mps &&
                           std::abs(telemetry.w_radps) < 10 * options.rest_speed_mps;
      if (!at_rest) rest_since_s = NAN;
      if (at_rest && std::isnan(rest_since_s)) rest_since_s = t;
      if (age > options.link_timeout_s) {
        finish(HostStatus::kLinkLost, "no telemetry from " + options.chair_label + " for " +
                                          secs(age) + " while stopping");
      } else if (!std::isnan(rest_since_s) && t - rest_since_s >= 0.2) {
        finished.store(true);
      } else if (since(stop_t0_ns) > options.stop_timeout_s) {
        finish(HostStatus::kStopped,
               "the chair did not come to rest within " + secs(options.stop_timeout_s));
      }
    }

    if (msg != nullptr && msg->send && !finished.load()) {
      if (!msg->frames.empty()) {
        for (const ReferencePayload& p : msg->frames) out.messages_sent += link.send(p) ? 1 : 0;
      } else {
        out.messages_sent += link.send(msg->command) ? 1 : 0;
      }
      if (msg == &m) source.sent();
    }
    ++out.periods;
    if (observer != nullptr) {
      HostPeriod hp;
      hp.t_s = t;
      hp.drive_t_s = drive_t;
      hp.phase = phase;
      hp.message = msg;
      hp.telemetry_fresh = fresh;
      hp.telemetry = have_telemetry ? &telemetry : nullptr;
      hp.telemetry_age_s = age;
      hp.counters = &link.session().counters();
      hp.peer_bound = link.session().bound();
      hp.wake_late_us = static_cast<double>(stats.last_late_ns) * 1e-3;
      hp.deadline_misses = stats.deadline_misses;
      observer->observe(hp);
    }
  };
  run_fixed_rate(period_s, 0, finished, step, &stats);

  out.counters = link.session().counters();
  out.drive_s = drive_t0_ns != 0 ? since(drive_t0_ns) : 0.0;
  if (out.status == HostStatus::kNoLink || out.status == HostStatus::kRefused ||
      out.status == HostStatus::kLinkLost)
    return out;
  // what the chair did while driving, most serious first
  const std::uint32_t seen = out.faults_seen;
  const std::uint32_t stop_bits = seen & ~kLimitBits & ~kRefuseBits;
  const bool stopped = stop_bits != 0 || manual_seen;
  if (interrupted && !(source_done && source.user_ends())) {
    out.status = HostStatus::kInterrupted;
    out.cause = "stopped by the user after " + secs(out.drive_s) + " of driving";
  } else if ((seen & kRefuseBits) != 0) {
    out.status = HostStatus::kRefused;
    out.cause = "the runtime rejected commands or samples: " + names_of(seen & kRefuseBits);
  } else if (stopped) {
    out.status = HostStatus::kStopped;
    out.cause = manual_seen ? "the mode switch went to manual; " : "";
    out.cause += "the supervisor stopped the chair: " + names_of(stop_bits);
  } else if (limited_later && !source.limits_expected()) {
    out.status = HostStatus::kLimited;
    out.cause =
        "the runtime rate-limited the setpoint after the start: " + names_of(seen & kLimitBits);
  } else if (out.status == HostStatus::kStopped) {
    // the stop timeout above
  } else {
    out.status = HostStatus::kOk;
  }
  if (start_ramp_s > 0.0 && !source.limits_expected()) {
    out.note = "start from rest: the runtime rate-limited the setpoint for the first " +
               secs(start_ramp_s) + " (" + names_of(seen & kLimitBits) +
               "): the reference starts faster than its acceleration limits allow";
  }
  if (end_ramp && !source.limits_expected()) {
    out.note += std::string(out.note.empty() ? "" : "; ") +
                "the stop at the end: the runtime rate-limited the setpoint to rest (the "
                "reference ends faster than its deceleration limits allow)";
  }
  return out;
}

}  // namespace wheeltwin::host
