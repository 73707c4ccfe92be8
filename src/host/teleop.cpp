#include "wheeltwin/host/teleop.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

namespace wheeltwin::host {

static_assert(sizeof(termios) <= 256, "termios is kept in a 256-byte buffer");

Key KeyDecoder::feed(unsigned char c) noexcept {
  if (escape_ == 1) {
    escape_ = c == '[' ? 2 : 0;
    return Key::kNone;
  }
  if (escape_ == 2) {
    escape_ = 0;
    switch (c) {
      case 'A':
        return Key::kForward;
      case 'B':
        return Key::kBack;
      case 'C':
        return Key::kRight;
      case 'D':
        return Key::kLeft;
      default:
        return Key::kNone;
    }
  }
  switch (c) {
    case 0x1b:
      escape_ = 1;
      return Key::kNone;
    case 'w':
    case 'W':
      return Key::kForward;
    case 's':
    case 'S':
      return Key::kBack;
    case 'a':
    case 'A':
      return Key::kLeft;
    case 'd':
    case 'D':
      return Key::kRight;
    case ' ':
      return Key::kStop;
    case '+':
    case '=':
      return Key::kFaster;
    case '-':
      return Key::kSlower;
    case 'q':
    case 'Q':
    case 0x03:  // Ctrl-C in raw mode
    case 0x04:  // Ctrl-D
      return Key::kQuit;
    default:
      return Key::kNone;
  }
}

void Teleop::press(Key k, double t_s) noexcept {
  const double v = p_.speed_mps * scale_, w = p_.yaw_rate_radps * scale_;
  switch (k) {
    case Key::kForward:
      held_ = {v, 0.0};
      break;
    case Key::kBack:
      held_ = {-0.5 * v, 0.0};
      break;
    case Key::kLeft:
      held_ = {0.0, w};
      break;
    case Key::kRight:
      held_ = {0.0, -w};
      break;
    case Key::kStop:
      held_ = {0.0, 0.0};
      break;
    case Key::kFaster:
      scale_ = std::min(2.0, scale_ + p_.scale_step);
      return;
    case Key::kSlower:
      scale_ = std::max(p_.scale_step, scale_ - p_.scale_step);
      return;
    case Key::kQuit:
      held_ = {0.0, 0.0};
      quit_ = true;
      return;
    case Key::kNone:
      return;
  }
  pressed_s_ = t_s;
}

runtime::CommandPayload Teleop::command(double t_s) const noexcept {
  if (quit_ || t_s - pressed_s_ > p_.deadman_s) return {0.0, 0.0};
  return held_;
}

TeleopSource::TeleopSource(int fd, const TeleopParams& p) : fd_(fd), teleop_(p) {
  // a terminal: raw (no line buffering, no echo, Ctrl-C as a byte); any input: non-blocking
  termios t{};
  if (::isatty(fd_) && ::tcgetattr(fd_, &t) == 0) {
    std::memcpy(old_termios_, &t, sizeof t);
    termios raw = t;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    raw_ = ::tcsetattr(fd_, TCSANOW, &raw) == 0;
  }
  old_flags_ = ::fcntl(fd_, F_GETFL);
  if (old_flags_ >= 0) ::fcntl(fd_, F_SETFL, old_flags_ | O_NONBLOCK);
}

TeleopSource::~TeleopSource() {
  if (old_flags_ >= 0) ::fcntl(fd_, F_SETFL, old_flags_);
  if (raw_) {
    termios t{};
    std::memcpy(&t, old_termios_, sizeof t);
    ::tcsetattr(fd_, TCSANOW, &t);
  }
}

HostMessage TeleopSource::message(double t_s) noexcept {
  unsigned char buf[64];
  for (int i = 0; i < 4; ++i) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n == 0) {
      teleop_.press(Key::kQuit, t_s);  // end of scripted input
      break;
    }
    if (n < 0) break;  // nothing waiting
    for (ssize_t j = 0; j < n; ++j) teleop_.press(decoder_.feed(buf[j]), t_s);
  }
  HostMessage m;
  m.command = teleop_.command(t_s);
  return m;
}

}  // namespace wheeltwin::host
