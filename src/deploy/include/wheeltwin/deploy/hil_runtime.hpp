// HIL: the chair runtime as a separate wheeltwin-controller process on the link backend,
// the twin playing its sub-controller (sensor frames out, actuation frames in) and its host
// (command frames out, telemetry in) over the authenticated link on loopback.
//
// Lock-step scheme. The runtime's loop runs on its own 200 Hz monotonic clock and accepts no
// external clock, so the twin follows that clock: it steps the physics by exactly one
// control period for each actuation frame the controller sends, and sends the next sensor
// and command frames right away (well within the period on loopback). The controller's next
// tick reads them, so the actuation computed from the state at t_k acts over [t_k, t_k+1),
// as in SIL, and the twin runs at real time because the controller does. Every controller
// tick is one period of twin time, always: when the twin is late (a tick passed before its
// sample arrived), the actuation already waiting is used without waiting, so the twin
// catches up; that period's actuation came from the previous period's sample (one period of
// latency, counted as a stale period).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "wheeltwin/common/child_process.hpp"
#include "wheeltwin/deploy/runtime_port.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"

namespace wheeltwin::deploy {

/// Settings of a HIL run.
struct HilOptions {
  std::filesystem::path controller_binary;  ///< Empty: find_controller_binary().
  double connect_timeout_s = 5.0;           ///< Start-up and link handshake must finish within [s].
  double actuation_timeout_s = 0.25;        ///< No actuation frame for this long ends the run [s].
  double stop_grace_s = 2.0;                ///< SIGTERM to SIGKILL [s].
  int fifo_priority = 70;  ///< SCHED_FIFO priority of the twin's thread while it plays the
                           ///< chair's I/O (below the controller's 80); 0: leave it.
  /// Non-empty: the controller runs on this configuration file unchanged (hardware.backend
  /// link, its link.key_file, its addresses), and the twin binds the file's link.chair and
  /// link.host peer addresses. Empty: a generated key and loopback configuration.
  std::filesystem::path controller_config;
  /// Non-empty: the controller records its own flight log here (`--log`), merged into the
  /// twin's log after the run (runtime_log_merge.hpp).
  std::filesystem::path runtime_log;
  /// The host is another process (wheeltwin-host): the controller's link.host and
  /// link.key_file are the configuration's (given or generated from it), the twin plays the
  /// sub-controller alone, sends no commands and gets no telemetry; the run starts once the
  /// controller's start-up sequence is done (drive power on in kStartupFrames consecutive
  /// actuation frames).
  bool external_host = false;
  static constexpr int kStartupFrames = 3;
};

/// What the link did during a HIL run.
struct HilStats {
  double connect_s = 0.0;              ///< Wall time from spawn to running [s].
  std::uint64_t periods = 0;           ///< Exchanges in the run.
  std::uint64_t actuation_frames = 0;  ///< Accepted actuation frames in the run.
  std::uint64_t stale_periods = 0;     ///< Periods whose actuation was computed before the
                                       ///< period's sample arrived (the twin was late).
  std::uint64_t dropped_frames = 0;    ///< Actuation frames lost to a backlog overflow.
  std::uint64_t telemetry_frames = 0;  ///< Accepted telemetry frames in the run.
  double max_wait_s = 0.0;             ///< Longest wait for an actuation frame [s].
  double max_sample_gap_s = 0.0;       ///< Longest wall time between two sensor frames [s].
  bool fifo = false;                   ///< The twin's thread ran under SCHED_FIFO.
  /// The rig kept real time: no stale period and no sensor frame later than two periods
  /// after the previous one (the controller takes an older sample as missing and stops).
  bool realtime = true;
};

/// The wheeltwin-controller executable: hint when not empty, else $WHEELTWIN_CONTROLLER when
/// set, else next to the running executable, else the build tree's. Empty, with *searched
/// listing the places, when it is not an executable file.
std::filesystem::path find_controller_binary(const std::filesystem::path& hint,
                                             std::string* searched);

/// The controller process and the twin's two link endpoints.
class HilRuntime final : public RuntimePort {
 public:
  /// Generates a link key (mode 0600) and a configuration (config with hardware.backend
  /// link and loopback endpoints on free ports) in a fresh temporary folder, or takes
  /// options.controller_config as it is, opens the twin's endpoints and starts the
  /// controller for at most run_duration_s plus a margin.
  /// Returns nullptr and sets *error on failure (missing binary, no ports, ...).
  static std::unique_ptr<HilRuntime> launch(const runtime::RuntimeConfig& config,
                                            double run_duration_s, const HilOptions& options,
                                            std::string* error);
  /// Stops the controller (SIGTERM, then SIGKILL) and removes the temporary folder.
  ~HilRuntime() override;

  bool start(const runtime::SensorSample& at_rest, std::string* error) override;
  control::Status exchange(double t_s, const runtime::SensorSample& sample, bool sample_ok,
                           const runtime::MotionCommand& command,
                           std::span<const runtime::ReferencePayload> reference, bool command_sent,
                           runtime::Actuation* out, const char** abort_cause) noexcept override;
  std::uint32_t faults() const noexcept override {
    return have_telemetry_ ? telemetry_.faults : 0u;
  }
  const char* name() const noexcept override { return "hil"; }

  const HilStats& stats() const noexcept { return stats_; }
  /// Stops the controller now; returns how it ended and the last lines of its output.
  std::string stop_controller();

 private:
  HilRuntime() = default;
  // set-up of launch(): a generated configuration (written to *config_file), or a file taken
  // as it is; both open the twin's endpoints
  bool generate_config(const runtime::RuntimeConfig& config, std::filesystem::path* config_file,
                       std::string* error);
  bool take_config(const std::filesystem::path& file, std::string* error);
  // reads every waiting frame: telemetry kept, actuation frames queued in arrival order
  void drain() noexcept;
  std::string failure(const std::string& what) const;
  void restore_scheduling() noexcept;

  HilOptions options_{};
  std::filesystem::path dir_;
  std::unique_ptr<runtime::LinkEndpoint> chair_;  // twin as sub-controller
  std::unique_ptr<runtime::LinkEndpoint> host_;   // twin as host (null: an external host)
  int drive_enabled_frames_ = 0;                  // consecutive actuation frames with power on
  std::unique_ptr<common::ChildProcess> child_;
  runtime::TelemetryPayload telemetry_{};
  bool have_telemetry_ = false;
  std::uint64_t telemetry_seen_ = 0;
  std::int64_t last_sample_ns_ = 0;   // when the last sensor frame went out
  std::int64_t period_ns_ = 5000000;  // the controller's period
  static constexpr std::size_t kQueue = 16;
  std::array<runtime::ActuationPayload, kQueue> queue_{};  // actuation frames not yet used
  std::size_t queue_head_ = 0;
  std::size_t queue_size_ = 0;
  bool sched_changed_ = false;  // the calling thread's scheduling before start(), to restore
  int old_policy_ = 0;
  int old_priority_ = 0;
  HilStats stats_{};
};

}  // namespace wheeltwin::deploy
