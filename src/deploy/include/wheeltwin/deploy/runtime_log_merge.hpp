// HIL runs: the twin only sees what crosses the link, the controller process logs the
// runtime's internals. After the run the runtime's estimate, law output and supervisor state
// are merged into the twin's flight log period by period, so a HIL twin log holds what a
// SIL one does.
#pragma once

#include <filesystem>
#include <string>

namespace wheeltwin::deploy {

/// What the merge did.
struct MergeReport {
  std::size_t twin_periods = 0;     ///< Data records of the twin's log.
  std::size_t matched = 0;          ///< Of those, periods given the runtime's values.
  std::size_t runtime_records = 0;  ///< Data records of the runtime's log.
};

/// The channels merged: est_*, law_torque_*, torque_*, ctrl_status and the supervisor's.
const char* const* merged_channels() noexcept;

/// Rewrites twin_log (one file, written and closed by the twin) with the merged channels
/// taken from runtime_log (the controller process's log of the same run). A runtime record
/// belongs to the twin's period whose sensor sample it read: the same encoder angles, found
/// in order within a window of 50 records. Unmatched periods keep the twin's values (NaN).
/// The file is replaced atomically (temporary file and rename). Throws std::runtime_error
/// (file and cause) when either log cannot be read or the result cannot be written.
/// host_channels: also the host's command and reference as the runtime followed them
/// (host_channels(); cmd_v_mps and cmd_w_radps from the runtime's ref_v_mps and ref_w_radps,
/// the speeds its law tracked), for a run whose host was another process; a period without
/// a match holds the previous period's.
MergeReport merge_runtime_log(const std::filesystem::path& twin_log,
                              const std::filesystem::path& runtime_log, bool host_channels = false);

/// The channels merged with host_channels, null-terminated.
const char* const* host_channels() noexcept;

}  // namespace wheeltwin::deploy
