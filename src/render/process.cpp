#include "process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace wheeltwin::render {

bool run_program(const std::vector<std::string>& args, std::string& error, const std::string& cwd) {
  char log_template[] = "/tmp/wheeltwin_proc_XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0) {
    error = "cannot create a temporary file for " + args.front() + "'s output";
    return false;
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  // child: stdin from /dev/null, stdout and stderr to the log
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_RDONLY);
    ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(log_fd);
  int status = 0;
  if (pid > 0) {
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  const bool ok = pid > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    // quote the last lines of the program's output
    std::ifstream in(log_template);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) lines.push_back(line);
    }
    error = args.front() + (pid < 0 ? ": cannot fork" : "") + " failed";
    if (pid > 0 && WIFEXITED(status))
      error += ", exit status " + std::to_string(WEXITSTATUS(status));
    for (std::size_t i = lines.size() > 4 ? lines.size() - 4 : 0; i < lines.size(); ++i)
      error += " | " + lines[i];
  }
  std::remove(log_template);
  return ok;
}

}  // namespace wheeltwin::render
