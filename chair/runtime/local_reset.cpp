#include "wheeltwin/runtime/local_reset.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wheeltwin::runtime {

std::unique_ptr<LocalResetInput> LocalResetInput::open(const LocalResetConfig& config,
                                                       std::string* error) {
  std::unique_ptr<LocalResetInput> in(new LocalResetInput(config));

  // the FIFO: created when missing, read without blocking, a write end kept open
  if (!config.fifo.empty()) {
    struct stat st {};
    if (::stat(config.fifo.c_str(), &st) != 0) {
      // 0620 whatever the umask: a button daemon in the file's group may write it
      if (errno != ENOENT || ::mkfifo(config.fifo.c_str(), 0620) != 0 ||
          ::chmod(config.fifo.c_str(), 0620) != 0) {
        *error = "local_reset.fifo = " + config.fifo + ": cannot create: " + std::strerror(errno);
        return nullptr;
      }
    } else if (!S_ISFIFO(st.st_mode)) {
      *error = "local_reset.fifo = " + config.fifo + ": exists and is not a named pipe";
      return nullptr;
    }
    in->fifo_fd_ = ::open(config.fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (in->fifo_fd_ >= 0)
      in->fifo_keep_fd_ = ::open(config.fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (in->fifo_fd_ < 0 || in->fifo_keep_fd_ < 0) {
      *error = "local_reset.fifo = " + config.fifo + ": cannot open: " + std::strerror(errno);
      return nullptr;
    }
  }

  // the GPIO value file, read from its start each period
  if (!config.gpio_value.empty()) {
    in->gpio_fd_ = ::open(config.gpio_value.c_str(), O_RDONLY | O_CLOEXEC);
    if (in->gpio_fd_ < 0 || in->read_gpio() < 0) {
      *error = "local_reset.gpio_value = " + config.gpio_value +
               ": cannot read a GPIO value (\"0\" or \"1\")" +
               (in->gpio_fd_ < 0 ? std::string(": ") + std::strerror(errno) : std::string());
      return nullptr;
    }
    in->gpio_was_active_ = in->read_gpio() == 1;
  }
  return in;
}

LocalResetInput::~LocalResetInput() {
  for (const int fd : {fifo_fd_, fifo_keep_fd_, gpio_fd_}) {
    if (fd >= 0) ::close(fd);
  }
}

bool LocalResetInput::poll() noexcept {
  // both polled every period, so that neither keeps an old press for later
  const bool fifo = fifo_fd_ >= 0 && poll_fifo();
  const bool gpio = gpio_fd_ >= 0 && poll_gpio();
  return fifo || gpio;
}

bool LocalResetInput::poll_fifo() noexcept {
  // complete lines only; a line longer than the buffer is ignored whole; at most 256 bytes a
  // period, so that a flooded pipe cannot stretch it (the rest is read in later periods)
  bool pressed = false;
  char buf[64];
  for (int reads = 0; reads < 4; ++reads) {
    const ssize_t n = ::read(fifo_fd_, buf, sizeof buf);
    if (n <= 0) break;
    for (ssize_t i = 0; i < n; ++i) {
      const char c = buf[i];
      if (c == '\n') {
        std::size_t len = line_bytes_;
        if (len > 0 && line_[len - 1] == '\r') --len;
        const bool reset =
            !line_overflow_ && len == 5 && std::memcmp(line_.data(), "reset", 5) == 0;
        if (reset) {
          pressed = true;
        } else {
          ++ignored_lines_;
        }
        line_bytes_ = 0;
        line_overflow_ = false;
      } else if (line_bytes_ < line_.size()) {
        line_[line_bytes_++] = c;
      } else {
        line_overflow_ = true;
      }
    }
  }
  return pressed;
}

int LocalResetInput::read_gpio() noexcept {
  char c = 0;
  if (::pread(gpio_fd_, &c, 1, 0) != 1 || (c != '0' && c != '1')) return -1;
  const bool high = c == '1';
  return high != config_.gpio_active_low ? 1 : 0;
}

bool LocalResetInput::poll_gpio() noexcept {
  // a press is the edge from released to pressed; an unreadable value is released
  const bool active = read_gpio() == 1;
  const bool pressed = active && !gpio_was_active_;
  gpio_was_active_ = active;
  return pressed;
}

std::string describe(const LocalResetConfig& config) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  if (config.console) add("console ('reset' + Enter on stdin)");
  if (!config.fifo.empty()) add("fifo " + config.fifo + " (a line 'reset')");
  if (!config.gpio_value.empty())
    add("gpio " + config.gpio_value +
        (config.gpio_active_low ? " (active low)" : " (active high)"));
  return "local reset: " +
         (out.empty() ? std::string("NONE (latched faults need a restart)") : out);
}

}  // namespace wheeltwin::runtime
