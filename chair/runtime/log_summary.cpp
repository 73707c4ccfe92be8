#include "wheeltwin/runtime/log_summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace wheeltwin::runtime::flightlog {
namespace {

// a logged value as an unsigned integer of type T: NaN and negatives 0, too large ones T's
// maximum (a file's channel table may give any channel any type; a u64 near its maximum reads
// back as 2^64, one past it)
template <typename T>
T to_unsigned(double v) {
  constexpr double kTop = static_cast<double>(std::numeric_limits<T>::max());
  if (!(v > 0.0)) return 0;
  if (v >= kTop) return std::numeric_limits<T>::max();
  return static_cast<T>(v);
}

// column c of every record
std::vector<double> column(const LogData& d, int c) {
  std::vector<double> v;
  if (c < 0) return v;
  v.reserve(d.records());
  for (std::size_t i = 0; i < d.records(); ++i) v.push_back(d.at(i, static_cast<std::size_t>(c)));
  return v;
}

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(
      v.size() - 1,
      static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - (q > 0.0 ? 1 : 0));
  return v[i];
}

}  // namespace

std::string fault_names(std::uint32_t bits) {
  // the SafetyFault bits of safety_supervisor.hpp, in bit order (a runtime test pins them)
  static const char* names[] = {"estop",   "over_temperature",     "obstacle", "watchdog",
                                "overrun", "joystick_not_neutral", "startup",  "sensor"};
  if (bits == 0) return "none";
  std::string s;
  for (int i = 0; i < 32; ++i) {
    if ((bits & (1u << i)) == 0) continue;
    if (!s.empty()) s += '+';
    s += i < 8 ? names[i] : "bit" + std::to_string(i);
  }
  return s;
}

LogSummary summarize(const LogData& d) {
  LogSummary s;
  s.records = d.records();
  s.crc_errors = d.crc_errors;
  s.trailing_bytes = d.trailing_bytes;
  s.clean_end = d.clean_end;
  s.lost = std::max(d.lost_reported, d.seq_gaps);
  if (s.records > 0) {
    s.first_seq = d.seq.front();
    s.last_seq = d.seq.back();
  }
  const std::vector<double> t = column(d, d.channel("t_s"));
  s.t_first_s = t.empty() ? NAN : t.front();
  s.t_last_s = t.empty() ? NAN : t.back();

  // supervisor events
  const int raised = d.channel("faults_raised"), cleared = d.channel("faults_cleared");
  if (raised >= 0 && cleared >= 0) {
    for (std::size_t i = 0; i < d.records(); ++i) {
      const auto r = to_unsigned<std::uint32_t>(d.at(i, static_cast<std::size_t>(raised)));
      const auto c = to_unsigned<std::uint32_t>(d.at(i, static_cast<std::size_t>(cleared)));
      if (r != 0 || c != 0) s.events.push_back({t.empty() ? NAN : t[i], r, c});
    }
  }

  // period timing
  const std::vector<double> step = column(d, d.channel("step_us"));
  const std::vector<double> wake = column(d, d.channel("wake_late_us"));
  if (!step.empty()) {
    s.step_p50_us = quantile(step, 0.5);
    s.step_p99_us = quantile(step, 0.99);
    s.step_max_us = quantile(step, 1.0);
  }
  if (!wake.empty()) {
    s.wake_p99_us = quantile(wake, 0.99);
    s.wake_max_us = quantile(wake, 1.0);
  }
  const std::vector<double> misses = column(d, d.channel("deadline_misses"));
  if (!misses.empty()) s.deadline_misses = to_unsigned<std::uint64_t>(misses.back());
  return s;
}

void write_csv(const LogData& d, std::ostream& out, bool with_header) {
  if (with_header) {
    for (std::size_t c = 0; c < d.channels.size(); ++c) {
      out << (c ? "," : "") << d.channels[c].name;
    }
    out << '\n';
  }
  std::string line;
  char buf[40];
  for (std::size_t i = 0; i < d.records(); ++i) {
    line.clear();
    for (std::size_t c = 0; c < d.channels.size(); ++c) {
      if (c) line += ',';
      const double v = d.at(i, c);
      const ChannelType t = d.channels[c].type;
      if (std::isnan(v)) {
        line += "nan";
        continue;
      }
      std::to_chars_result r{};
      if (t == ChannelType::kF64) {
        r = std::to_chars(buf, buf + sizeof buf, v);
      } else if (t == ChannelType::kF32) {
        r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
      } else if (t == ChannelType::kI32) {
        r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
      } else {
        r = std::to_chars(buf, buf + sizeof buf, to_unsigned<unsigned long long>(v));
      }
      line.append(buf, r.ptr);
    }
    line += '\n';
    out << line;
  }
}

void append_segment(LogData* into, const LogData& next, const std::string& next_name) {
  bool same = into->channels.size() == next.channels.size();
  for (std::size_t c = 0; same && c < next.channels.size(); ++c) {
    same = into->channels[c].name == next.channels[c].name &&
           into->channels[c].type == next.channels[c].type;
  }
  if (!same) {
    throw LogError(next_name +
                   ": its channel table differs from the first file's: not a "
                   "segment of the same log");
  }
  if (!into->seq.empty() && !next.seq.empty() && next.seq.front() > into->seq.back() + 1)
    into->seq_gaps += next.seq.front() - into->seq.back() - 1;
  into->values.insert(into->values.end(), next.values.begin(), next.values.end());
  into->seq.insert(into->seq.end(), next.seq.begin(), next.seq.end());
  into->seq_gaps += next.seq_gaps;
  into->lost_reported = std::max(into->lost_reported, next.lost_reported);
  into->crc_errors += next.crc_errors;
  into->trailing_bytes += next.trailing_bytes;
  into->clean_end = next.clean_end;
  into->file_bytes += next.file_bytes;
  for (const std::string& p : next.problems) into->problems.push_back(next_name + ": " + p);
}

}  // namespace wheeltwin::runtime::flightlog
