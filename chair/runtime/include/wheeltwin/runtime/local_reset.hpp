// The local reset of the main controller: the input that clears a latched over-temperature
// shutdown or sensor fault. It is local by design (no link frame carries it): the console
// ('reset' + Enter on stdin), a named pipe a local button daemon writes to, or a GPIO line
// read through its sysfs value file. Configured in the local_reset: section of chair.yaml.
#pragma once

#include <array>
#include <memory>
#include <string>

namespace wheeltwin::runtime {

/// Where the local reset comes from (local_reset: section). Any number may be enabled.
struct LocalResetConfig {
  bool console = true;           ///< 'reset' + Enter on the controller's stdin.
  std::string fifo;              ///< Named pipe (created 0620 when missing): a line 'reset'.
  std::string gpio_value;        ///< GPIO sysfs value file ("0"/"1"): a press is an edge to active.
  bool gpio_active_low = false;  ///< The GPIO reads 0 while the button is pressed.
};

/// The file-based reset inputs (fifo and gpio_value), polled once per control period.
class LocalResetInput {
 public:
  /// Opens the configured files (creating the FIFO when missing). Returns nullptr and sets
  /// *error ("local_reset.fifo = PATH: ...") when one cannot be opened. Set-up only.
  static std::unique_ptr<LocalResetInput> open(const LocalResetConfig& config, std::string* error);
  ~LocalResetInput();
  LocalResetInput(const LocalResetInput&) = delete;
  LocalResetInput& operator=(const LocalResetInput&) = delete;

  /// True once per press: a complete line 'reset' read from the FIFO since the last poll, or
  /// the GPIO having become active since the last poll (a button held at start-up counts
  /// only after it was released). Never allocates, never blocks.
  bool poll() noexcept;

  /// FIFO lines other than 'reset' (ignored) since opening.
  unsigned long ignored_lines() const noexcept { return ignored_lines_; }

 private:
  explicit LocalResetInput(const LocalResetConfig& config) noexcept : config_(config) {}
  bool poll_fifo() noexcept;
  bool poll_gpio() noexcept;
  // -1 when unreadable, else 1 while the button is pressed
  int read_gpio() noexcept;

  LocalResetConfig config_;
  int fifo_fd_ = -1;
  int fifo_keep_fd_ = -1;  // a write end held open, so that a writer closing is not an EOF
  int gpio_fd_ = -1;
  bool gpio_was_active_ = true;  // a button active at start-up is not a press
  std::array<char, 16> line_{};
  std::size_t line_bytes_ = 0;
  bool line_overflow_ = false;
  unsigned long ignored_lines_ = 0;
};

/// One line describing the enabled inputs, for the start-up report
/// ("local reset: console, fifo /run/wheeltwin/reset").
std::string describe(const LocalResetConfig& config);

}  // namespace wheeltwin::runtime
