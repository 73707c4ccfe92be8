#include "wheeltwin/input/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::input {
namespace {

// the rule a file of this mode and size breaks; empty when it is a readable input
std::string mode_problem(const struct stat& st, std::uintmax_t max_bytes) {
  if (S_ISDIR(st.st_mode)) return "is a directory: must be a regular file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO: must be a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device: must be a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket: must be a regular file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes) {
    return "is " + std::to_string(size) + " bytes: must be at most " + size_text(max_bytes);
  }
  return "";
}

std::string errno_problem(int err) {
  if (err == ENOENT) return "no such file";
  return std::string("cannot be read: ") + std::strerror(err);
}

}  // namespace

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::string regular_file_problem(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno_problem(errno);
  return mode_problem(st, max_bytes);
}

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  // non-blocking: opening a FIFO must not wait for a writer
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw input::SetupError(path.string(), errno_problem(errno));
  struct stat st {};
  std::string problem = ::fstat(fd, &st) != 0 ? errno_problem(errno) : mode_problem(st, max_bytes);
  std::string text;
  if (problem.empty()) {
    // read to the end, never past the limit (the file may grow after fstat)
    text.resize(static_cast<std::size_t>(st.st_size));
    std::size_t used = 0;
    while (problem.empty()) {
      if (used == text.size()) {
        if (text.size() > max_bytes) {
          problem = "grew past " + size_text(max_bytes) + " while being read";
          break;
        }
        text.resize(std::min<std::uintmax_t>(max_bytes + 1, text.size() + 4096));
      }
      const ssize_t n = ::read(fd, text.data() + used, text.size() - used);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) problem = errno_problem(errno);
      if (n <= 0) break;
      used += static_cast<std::size_t>(n);
    }
    text.resize(used);
  }
  ::close(fd);
  if (!problem.empty()) throw input::SetupError(path.string(), problem);
  return text;
}

}  // namespace wheeltwin::input
