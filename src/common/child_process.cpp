#include "wheeltwin/common/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "wheeltwin/common/temp_file.hpp"

namespace wheeltwin::common {

std::unique_ptr<ChildProcess> ChildProcess::spawn(const std::filesystem::path& binary,
                                                  const std::vector<std::string>& args,
                                                  const SpawnOptions& options, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(binary, ec) || ::access(binary.c_str(), X_OK) != 0) {
    error = binary.string() + ": not an executable file";
    return nullptr;
  }

  // everything the child needs is prepared before fork: after it only exec-safe calls
  std::vector<std::string> argv_text{binary.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string cwd = options.cwd.string();
  const int log_fd =
      ::open(options.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (log_fd < 0) {
    error = options.log_file.string() + ": cannot open the log of " + binary.filename().string() +
            ": " + std::strerror(errno);
    return nullptr;
  }
  int in_fds[2] = {-1, -1};
  const bool in_ok = options.stdin_pipe
                         ? ::pipe2(in_fds, O_CLOEXEC) == 0
                         : (in_fds[0] = ::open("/dev/null", O_RDONLY | O_CLOEXEC)) >= 0;
  if (!in_ok) {
    error = "cannot create the standard input of " + binary.filename().string() + ": " +
            std::strerror(errno);
    ::close(log_fd);
    return nullptr;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // child: optionally die with the twin, stdin and output redirected, then exec
    if (options.die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(126);
    }
    ::dup2(in_fds[0], STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(in_fds[0]);
  ::close(log_fd);
  if (pid < 0) {
    if (in_fds[1] >= 0) ::close(in_fds[1]);
    error = binary.filename().string() + ": cannot fork: " + std::strerror(fork_errno);
    return nullptr;
  }
  return std::unique_ptr<ChildProcess>(new ChildProcess(pid, in_fds[1]));
}

ChildProcess::~ChildProcess() {
  close_stdin();
  stop(2.0);
}

void ChildProcess::close_stdin() noexcept {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
}

bool ChildProcess::running() noexcept {
  if (reaped_) return false;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == pid_ || (r < 0 && errno == ECHILD)) {
    reaped_ = true;
    wait_status_ = r == pid_ ? st : 0;
    return false;
  }
  return true;
}

void ChildProcess::wait() noexcept {
  close_stdin();
  if (reaped_) return;
  int st = 0;
  pid_t r = 0;
  while ((r = ::waitpid(pid_, &st, 0)) < 0 && errno == EINTR) {
  }
  reaped_ = true;
  wait_status_ = r == pid_ ? st : 0;
}

void ChildProcess::stop(double grace_s) noexcept {
  if (!running()) return;
  ::kill(pid_, SIGTERM);
  const long polls = static_cast<long>(grace_s / 0.005) + 1;
  const timespec nap{0, 5000000};
  for (long i = 0; i < polls; ++i) {
    if (!running()) return;
    ::nanosleep(&nap, nullptr);
  }
  ::kill(pid_, SIGKILL);
  wait();
}

int ChildProcess::exit_status() const noexcept {
  return reaped_ && WIFEXITED(wait_status_) ? WEXITSTATUS(wait_status_) : -1;
}

int ChildProcess::term_signal() const noexcept {
  return reaped_ && WIFSIGNALED(wait_status_) ? WTERMSIG(wait_status_) : 0;
}

std::string ChildProcess::exit_description() const {
  if (!reaped_) return "running";
  if (WIFEXITED(wait_status_)) {
    const int code = WEXITSTATUS(wait_status_);
    if (code == 127) return "exited with status 127 (could not be executed)";
    return "exited with status " + std::to_string(code);
  }
  if (WIFSIGNALED(wait_status_))
    return "killed by signal " + std::to_string(WTERMSIG(wait_status_));
  return "ended";
}

std::string ChildProcess::failure_text(const std::string& what,
                                       const std::filesystem::path& log) const {
  std::string out = what;
  if (exit_status() >= 0) out += ", exit status " + std::to_string(exit_status());
  if (term_signal() != 0) out += ", killed by signal " + std::to_string(term_signal());
  const std::string tail = tail_lines(log, 4);
  if (!tail.empty()) out += ": " + tail;
  return out;
}

std::filesystem::path find_executable(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) {
    return ::access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name)
                                             : std::filesystem::path();
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
      return candidate;
  }
  return {};
}

bool run_program(const std::vector<std::string>& args, std::string& error,
                 const std::filesystem::path& cwd) {
  TempFile log;
  if (!log.create("wheeltwin_proc_", error)) return false;
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  std::string spawn_error;
  auto child =
      ChildProcess::spawn(args.front(), rest, {log.path(), false, false, cwd}, spawn_error);
  if (child == nullptr) {
    error = args.front() + " failed: " + spawn_error;
    return false;
  }
  child->wait();
  if (child->exit_status() == 0) return true;
  error = child->failure_text(args.front() + " failed", log.path());
  return false;
}

}  // namespace wheeltwin::common
