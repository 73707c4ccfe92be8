// A child process of the twin (the HIL wheeltwin-controller): started with its output in a
// log file and stdin on /dev/null, asked to stop with SIGTERM, killed when it does not, and
// never left behind (it receives SIGTERM when the twin dies, and the destructor stops it).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wheeltwin::deploy {

/// A started child process.
class ChildProcess {
 public:
  /// Starts binary with args, stdout and stderr appended to log_file. Returns nullptr and
  /// sets *error when binary is not an executable file or the process cannot be created.
  /// Set-up only.
  static std::unique_ptr<ChildProcess> spawn(const std::filesystem::path& binary,
                                             const std::vector<std::string>& args,
                                             const std::filesystem::path& log_file,
                                             std::string* error);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// True while the process runs (reaps it when it has ended). Never allocates.
  bool running() noexcept;
  /// SIGTERM, up to grace_s [s] to exit, then SIGKILL; returns once the process is reaped.
  void stop(double grace_s) noexcept;
  /// How it ended: "exited with status N", "killed by signal N", or "running".
  std::string exit_description() const;
  /// Exit status when it exited normally, else -1.
  int exit_status() const noexcept;
  pid_t pid() const noexcept { return pid_; }

 private:
  explicit ChildProcess(pid_t pid) noexcept : pid_(pid) {}
  pid_t pid_ = -1;
  bool reaped_ = false;
  int wait_status_ = 0;
};

/// The last max_lines lines of a text file ("" when unreadable), for error messages.
std::string tail_lines(const std::filesystem::path& file, int max_lines);

}  // namespace wheeltwin::deploy
