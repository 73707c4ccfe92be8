// Keyboard teleoperation for wheeltwin-host: keys (arrows or WASD, space to stop) become
// velocity commands that hold only while keys keep coming (a deadman: a terminal repeats a
// held key), read from a terminal in raw mode or from scripted input on stdin.
#pragma once

#include <cstdint>

#include "wheeltwin/host/host_link.hpp"

namespace wheeltwin::host {

/// One decoded key.
enum class Key { kNone, kForward, kBack, kLeft, kRight, kStop, kFaster, kSlower, kQuit };

/// Turns terminal bytes into keys: ESC [ A/B/C/D (arrows), w a s d (either case), space,
/// + and - (speed), q, Ctrl-C and Ctrl-D (quit). Other bytes are ignored.
class KeyDecoder {
 public:
  /// The key completed by byte c, or kNone.
  Key feed(unsigned char c) noexcept;

 private:
  int escape_ = 0;  // 0 none, 1 after ESC, 2 after ESC [
};

/// Settings of teleoperation.
struct TeleopParams {
  double speed_mps = 0.5;       ///< Forward speed of a forward key [m/s] (backward: half).
  double yaw_rate_radps = 0.6;  ///< Yaw rate of a turn key [rad/s].
  double deadman_s = 0.6;       ///< A motion key holds its command this long [s].
  double scale_step = 0.25;     ///< + and - change the speeds by this fraction.
};

/// The command of the keys pressed so far. Never allocates, never throws.
class Teleop {
 public:
  explicit Teleop(const TeleopParams& p) noexcept : p_(p) {}
  /// Key k pressed at t_s [s].
  void press(Key k, double t_s) noexcept;
  /// The command at t_s [s]: the last motion key's, until deadman_s after it; else rest.
  runtime::CommandPayload command(double t_s) const noexcept;
  bool quit() const noexcept { return quit_; }
  double scale() const noexcept { return scale_; }

 private:
  TeleopParams p_;
  runtime::CommandPayload held_{};
  double pressed_s_ = -1e300;
  double scale_ = 1.0;
  bool quit_ = false;
};

/// A DriveSource reading keys from a file descriptor (stdin): a terminal is put into raw,
/// non-blocking mode for the run and restored after; end of input or a quit key ends the run.
class TeleopSource final : public DriveSource {
 public:
  TeleopSource(int fd, const TeleopParams& p);
  ~TeleopSource() override;
  TeleopSource(const TeleopSource&) = delete;
  TeleopSource& operator=(const TeleopSource&) = delete;

  HostMessage message(double t_s) noexcept override;
  bool done(double) const noexcept override { return teleop_.quit(); }
  bool user_ends() const noexcept override { return true; }
  bool limits_expected() const noexcept override { return true; }
  bool terminal() const noexcept { return raw_; }

 private:
  int fd_;
  bool raw_ = false;
  int old_flags_ = -1;
  unsigned char old_termios_[256]{};  // struct termios, kept opaque here
  KeyDecoder decoder_;
  Teleop teleop_;
};

}  // namespace wheeltwin::host
