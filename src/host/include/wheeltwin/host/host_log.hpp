// The host's side of a run in the flight-log format (docs/log-format.md, source "host"):
// every period, what went out (command or reference sample) and the newest telemetry with
// its age and the link's counters. `wheeltwin log info|export` reads it.
#pragma once

#include <string>
#include <vector>

#include "wheeltwin/host/host_link.hpp"
#include "wheeltwin/runtime/log_writer.hpp"

namespace wheeltwin::host {

/// A PeriodObserver writing each period into a flight log through the runtime's LogWriter.
class HostLog final : public PeriodObserver {
 public:
  /// Opens target (a file, or a new file in a directory) with meta in its header.
  /// False and *error on failure. Set-up only.
  bool open(const std::string& target, std::vector<runtime::flightlog::LogMeta> meta,
            std::string* error);
  void observe(const HostPeriod& p) noexcept override;
  /// Drains and closes the log; returns "N records written, M lost" with the file.
  std::string close();

  /// The host log's channels, in record order.
  static std::vector<runtime::flightlog::ChannelSpec> channels();

 private:
  runtime::flightlog::LogWriter writer_;
  std::vector<runtime::flightlog::ChannelSpec> channels_;
  std::vector<std::uint8_t> payload_;
  std::uint32_t last_faults_ = 0;
};

}  // namespace wheeltwin::host
