// Child processes of the twin (ffmpeg, gnuplot, the HIL wheeltwin-controller): one way to
// start them, with stdin on /dev/null or a pipe and their output in a log file, and one way to
// wait for them, stop them and say how they ended.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wheeltwin::common {

/// How a child is started.
struct SpawnOptions {
  std::filesystem::path log_file;  ///< stdout and stderr are appended here (required).
  bool stdin_pipe = false;         ///< true: stdin is a pipe written through stdin_fd().
  bool die_with_parent = false;    ///< true: the child gets SIGTERM when the twin dies.
  std::filesystem::path cwd;       ///< Working folder of the child; empty: this process's.
};

/// A started child process. The destructor stops it (see stop) if it still runs.
class ChildProcess {
 public:
  /// Starts binary with args. Returns nullptr and sets error when binary is not an
  /// executable file, the log cannot be opened or the process cannot be created. Set-up only.
  static std::unique_ptr<ChildProcess> spawn(const std::filesystem::path& binary,
                                             const std::vector<std::string>& args,
                                             const SpawnOptions& options, std::string& error);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The write end of the child's stdin pipe, or -1 (no pipe, or closed).
  int stdin_fd() const noexcept { return stdin_fd_; }
  /// Closes the stdin pipe (the child then reads end of file).
  void close_stdin() noexcept;
  /// True while the process runs (reaps it when it has ended). Never allocates.
  bool running() noexcept;
  /// Closes stdin and waits until the process ends.
  void wait() noexcept;
  /// SIGTERM, up to grace_s [s] to exit, then SIGKILL; returns once the process is reaped.
  void stop(double grace_s) noexcept;
  /// Exit status when it exited normally, else -1.
  int exit_status() const noexcept;
  /// The signal that killed it, else 0.
  int term_signal() const noexcept;
  /// How it ended: "exited with status N", "killed by signal N", or "running".
  std::string exit_description() const;
  /// An error message for an ended child: `what`, its exit status or signal, then ": " and the
  /// last four lines of `log` (its output).
  std::string failure_text(const std::string& what, const std::filesystem::path& log) const;
  pid_t pid() const noexcept { return pid_; }

 private:
  ChildProcess(pid_t pid, int stdin_fd) noexcept : pid_(pid), stdin_fd_(stdin_fd) {}
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  bool reaped_ = false;
  int wait_status_ = 0;
};

/// Finds an executable: `name` itself when it contains a slash, else the first match on PATH.
/// Returns an empty path when there is none.
std::filesystem::path find_executable(const std::string& name);

/// Runs `args` (args[0] an executable path) to completion with stdin on /dev/null, in the
/// folder `cwd` (empty: this process's). Returns true when it exits with status 0; otherwise
/// `error` holds "<program> failed", its exit status and the last lines it printed.
bool run_program(const std::vector<std::string>& args, std::string& error,
                 const std::filesystem::path& cwd = {});

}  // namespace wheeltwin::common
