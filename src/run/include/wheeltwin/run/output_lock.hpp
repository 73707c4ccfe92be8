// One writer per output folder: the folder is created and checked writable before anything is
// simulated, and an exclusive lock on DIR/.wheeltwin.lock refuses a second process writing the
// same folder (the last writer would otherwise win file by file).
#pragma once

#include <filesystem>

namespace wheeltwin::run {

/// Holds the lock on an output folder for its lifetime (the kernel releases it when the process
/// ends, however it ends).
class OutputLock {
 public:
  /// Creates dir, checks that a file can be written in it and takes the lock. Throws
  /// std::runtime_error naming dir and the reason (not writable, or held by another process).
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace wheeltwin::run
