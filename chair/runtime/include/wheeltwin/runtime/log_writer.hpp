// The flight-log writer: the control period hands it one record per period through a
// preallocated lock-free ring (push() never allocates, blocks or touches the disk); a writer
// thread under the normal scheduler (never the loop's SCHED_FIFO) frames the records
// (docs/log-format.md), writes them, syncs the file once a second and rotates files at a size cap.
// A full ring drops the record and counts it; the count is written into the log.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "wheeltwin/runtime/log_format.hpp"
#include "wheeltwin/runtime/log_ring.hpp"

namespace wheeltwin::runtime::flightlog {

/// One metadata entry of the header: a key and a UTF-8 text value.
struct LogMeta {
  std::string key;
  std::string value;
};

/// One column of the records: name, unit ("-" when dimensionless) and storage type.
struct ChannelSpec {
  std::string name;
  std::string unit;
  ChannelType type = ChannelType::kF64;
};

/// How the writer runs.
struct WriterOptions {
  std::size_t ring_records = 4096;  ///< Ring capacity [records] (rounded up to a power of 2).
  double max_file_mb = 64.0;        ///< A file is closed and the next begun at this size [MiB].
  int max_files = 0;                ///< Files kept; older ones are deleted (0: keep all).
  double sync_interval_s = 1.0;     ///< fdatasync at most this often [s].
};

/// The header bytes of a log file (magic through header CRC) for meta and channels.
std::vector<std::uint8_t> encode_header(const std::vector<LogMeta>& meta,
                                        const std::vector<ChannelSpec>& channels);

/// Bytes of one data record's payload for channels.
std::size_t payload_bytes(const std::vector<ChannelSpec>& channels) noexcept;

/// Writes a log from a real-time producer. open() and close() are set-up calls.
class LogWriter {
 public:
  LogWriter() = default;
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  ~LogWriter();

  /// Opens target and starts the writer thread. target is a file path, or a directory
  /// (existing, or a path ending in '/') in which flight-<UTC time>.wtlog is created. Rotated
  /// files are <stem>-0001<ext>, <stem>-0002<ext>, ... beside the first. False and *error
  /// when the first file cannot be created.
  bool open(const std::string& target, std::vector<LogMeta> meta, std::vector<ChannelSpec> channels,
            const WriterOptions& options, std::string* error);

  /// Producer (the control period): queues one data record of payload_bytes() bytes. Never
  /// allocates, blocks or waits on the disk; false when the ring is full (the record is lost
  /// and counted) or the writer is not open.
  bool push(const std::uint8_t* payload) noexcept;

  /// Drains the ring, writes the end record, closes the file and joins the thread.
  void close();

  bool is_open() const noexcept { return open_; }
  std::size_t payload_bytes() const noexcept { return payload_bytes_; }
  const std::vector<ChannelSpec>& channels() const noexcept { return channels_; }
  /// Records written to disk so far.
  std::uint64_t records_written() const noexcept { return written_.load(); }
  /// Records dropped so far (ring full, or a write error).
  std::uint64_t records_lost() const noexcept { return lost_.load(); }
  /// The files of this log still on disk, oldest first (after close()).
  std::vector<std::string> files() const;
  /// The first write error, empty when none.
  std::string write_error() const;

 private:
  void run() noexcept;
  bool start_file(std::string* error);
  void end_file() noexcept;
  void emit(RecordKind kind, std::uint64_t seq, const std::uint8_t* payload,
            std::size_t bytes) noexcept;
  void flush() noexcept;
  std::string segment_path(int index) const;
  void fail(const std::string& what) noexcept;

  std::vector<LogMeta> meta_;
  std::vector<ChannelSpec> channels_;
  WriterOptions options_{};
  std::size_t payload_bytes_ = 0;
  RecordRing ring_;
  std::vector<std::uint8_t> scratch_;  // producer: seq + payload of the slot being pushed
  std::uint64_t next_seq_ = 0;         // producer: sequence number of the next period

  // writer thread
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> lost_{0};
  std::uint64_t lost_logged_ = 0;
  std::uint64_t last_seq_ = 0;
  std::vector<std::uint8_t> out_;    // framed records not yet written
  std::vector<std::uint8_t> frame_;  // one framed record
  int fd_ = -1;
  std::uint64_t file_bytes_ = 0;
  int segment_ = 0;
  std::string base_dir_, stem_, ext_;
  mutable std::mutex files_mutex_;
  std::deque<std::string> files_;
  std::string error_;
  bool open_ = false;
};

}  // namespace wheeltwin::runtime::flightlog
