// The flight-log reader (docs/log-format.md): the header, the channel table and every whole
// record with a valid CRC. A file cut at any byte reads to its last whole record; a damaged
// record is reported (offset, CRC) and reading resumes at the next valid record. It needs no
// compiled-in layout: the channels come from the file.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "wheeltwin/runtime/log_writer.hpp"

namespace wheeltwin::runtime::flightlog {

/// A file that is not a readable flight log: not one at all, a damaged or cut header, or
/// another format version. what() names the file and the rule.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What one log file holds.
struct LogData {
  std::uint16_t version = 0;
  std::vector<LogMeta> meta;
  std::vector<ChannelSpec> channels;
  std::size_t header_bytes = 0;
  std::uint64_t file_bytes = 0;
  std::vector<double> values;         ///< Data records, row-major (records() x channels.size()).
  std::vector<std::uint64_t> seq;     ///< Sequence number of each data record.
  std::uint64_t lost_reported = 0;    ///< Records the writer said it dropped (lost/end records).
  std::uint64_t seq_gaps = 0;         ///< Sequence numbers missing between read records.
  std::uint64_t crc_errors = 0;       ///< Damaged records skipped.
  std::uint64_t trailing_bytes = 0;   ///< Bytes of a cut last record (a crash or a copy cut short).
  bool clean_end = false;             ///< The end record is present (the writer closed the file).
  std::vector<std::string> problems;  ///< One line per damaged place: "offset N: ...".

  std::size_t records() const noexcept { return seq.size(); }
  double at(std::size_t row, std::size_t col) const noexcept {
    return values[row * channels.size() + col];
  }
  /// Index of the channel called name, or -1.
  int channel(std::string_view name) const noexcept;
  /// The metadata value for key, or fallback.
  std::string meta_value(std::string_view key, const std::string& fallback = "") const;
};

/// Parses bytes (named name in messages). Throws LogError when the header cannot be read.
LogData parse_log(std::span<const std::uint8_t> bytes, const std::string& name);
/// Reads and parses the file at path. Throws LogError.
LogData read_log(const std::string& path);

}  // namespace wheeltwin::runtime::flightlog
