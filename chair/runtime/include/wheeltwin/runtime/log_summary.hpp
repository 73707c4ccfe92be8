// What a flight log holds, for `wheeltwin log info` and `log export`: the header's
// identity, the channels, duration and records, what was lost or damaged, the supervisor's
// events and the period timing; and the records as CSV. Reads any channel table: a channel
// the summary looks for and does not find is left out.
#pragma once

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "wheeltwin/runtime/log_reader.hpp"

namespace wheeltwin::runtime::flightlog {

/// One supervisor event: fault bits raised or cleared at a record.
struct LogEvent {
  double t_s = 0.0;
  std::uint32_t raised = 0;
  std::uint32_t cleared = 0;
};

/// Figures of one log (or of its segments read in order).
struct LogSummary {
  std::uint64_t records = 0;
  std::uint64_t first_seq = 0, last_seq = 0;
  double t_first_s = 0.0, t_last_s = 0.0;  ///< First and last t_s (NaN without a t_s channel).
  std::uint64_t lost = 0;                  ///< max(writer's count, sequence gaps).
  std::uint64_t crc_errors = 0;
  std::uint64_t trailing_bytes = 0;
  bool clean_end = false;
  std::vector<LogEvent> events;  ///< From faults_raised / faults_cleared.
  double step_p50_us = NAN, step_p99_us = NAN, step_max_us = NAN;
  double wake_p99_us = NAN, wake_max_us = NAN;
  std::uint64_t deadline_misses = 0;  ///< Last deadline_misses value.
};

/// Summarises d.
LogSummary summarize(const LogData& d);

/// Names of the set SafetyFault bits of bits, joined by '+' ("none" for 0).
std::string fault_names(std::uint32_t bits);

/// Writes d's records as CSV: a header line of channel names, then one row per record
/// (integers as integers, floats as the shortest text that reads back to the same
/// value of their type, NaN as nan).
void write_csv(const LogData& d, std::ostream& out, bool with_header = true);

/// Appends next's records to *into. Throws LogError when their channel tables differ.
void append_segment(LogData* into, const LogData& next, const std::string& next_name);

}  // namespace wheeltwin::runtime::flightlog
