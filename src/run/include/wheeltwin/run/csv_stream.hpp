// A text file written as a run goes: appended to a preallocated buffer that is flushed to a
// temporary file in the target's folder when it fills, then renamed into place at the end, so
// a reader never sees a half-written file under the final name.
#pragma once

#include <filesystem>
#include <string>

namespace wheeltwin::run {

class CsvStream {
 public:
  /// Opens a temporary file beside path. Throws std::runtime_error naming it on failure.
  explicit CsvStream(std::filesystem::path path);
  /// Removes the temporary file when finish() was not reached.
  ~CsvStream();
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;

  /// The buffer to append a line to; call commit_line() after each line.
  std::string& line_buffer() noexcept { return buffer_; }
  /// Flushes the buffer to the file once it holds more than the flush size. Never throws or
  /// allocates; a failed write is remembered for finish().
  void commit_line() noexcept;
  /// Flushes, closes and renames the file to dir / the target's file name. Throws
  /// std::runtime_error naming the file when any write failed. A second call does nothing.
  void finish(const std::filesystem::path& dir);
  /// True once finish() ran.
  bool finished() const noexcept { return finished_; }

 private:
  void flush() noexcept;

  std::filesystem::path path_, tmp_;
  std::string buffer_;
  int fd_ = -1;
  int errno_ = 0;  // the first failed write's errno (0: none)
  bool finished_ = false;
};

}  // namespace wheeltwin::run
