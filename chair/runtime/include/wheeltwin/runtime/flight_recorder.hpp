// The chair's flight recorder: one record per control period (timing, the sensor sample,
// the host command, the reference, the estimator's state, the law's output and the applied
// torque, PWM and drive power, the supervisor's state and events) into a flight log
// (log_writer.hpp, docs/log-format.md). The twin writes the same channels, plus its ground
// truth, for plain, SIL and HIL runs.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/log_writer.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"

namespace wheeltwin::runtime {

/// Timing of one period of the fixed-rate loop.
struct PeriodTiming {
  double t_s = 0.0;                   ///< Runtime clock at the period's deadline [s].
  std::uint64_t cycle = 0;            ///< Periods run before this one.
  double wake_late_s = 0.0;           ///< How late the loop woke after the deadline [s].
  double step_s = 0.0;                ///< Time the period's work took up to the record [s].
  std::uint64_t deadline_misses = 0;  ///< Misses before this period.
};

/// The timing of the period of run_fixed_rate() now running: t_s the runtime clock,
/// deadline_s the period's monotonic deadline [s], stats the loop's statistics so far.
/// Reads CLOCK_MONOTONIC; never allocates.
PeriodTiming period_timing(double t_s, double deadline_s, const LoopStats& stats) noexcept;

/// Everything one period's record holds. Fields a writer does not know stay NaN or zero.
struct PeriodRecord {
  PeriodTiming timing{};
  bool sample_ok = false;
  SensorSample sample{};
  bool have_command = false;  ///< A host command (or the twin's reference speeds) was present.
  MotionCommand command{};
  control::Reference ref{};
  control::PlantState state{};  ///< The estimator's state (odometry, slip estimate).
  bool estimates_slip = false;  ///< The slip-state estimator feeds the law.
  Eigen::Vector2d law_torque_Nm = Eigen::Vector2d::Constant(NAN);  ///< Before the limits.
  Eigen::Vector2d torque_Nm = Eigen::Vector2d::Constant(NAN);      ///< After the limits.
  int status = 0;               ///< control::Status of the period.
  bool have_actuation = false;  ///< PWM and drive power are the runtime's.
  Actuation actuation{};
  bool have_safety = false;  ///< The supervisor's fields are filled.
  SafetyOutput safety{};
  std::uint32_t faults_raised = 0;   ///< Fault bits set since the previous record (events).
  std::uint32_t faults_cleared = 0;  ///< Fault bits cleared since the previous record.
  std::uint32_t sensor_checks = 0;   ///< SensorCheck bits this period's sample broke.
  std::uint32_t latched_sensor_bits = 0;
  bool over_temperature_latched = false;
  // the twin's ground truth and plant side (twin logs only)
  control::Oracle truth{};
  Eigen::Vector2d plant_torque_Nm = Eigen::Vector2d::Constant(NAN);  ///< At the wheels.
  Eigen::Vector2d motor_current_A = Eigen::Vector2d::Constant(NAN);
};

/// Fills the runtime's part of *r from one ChairController period (set timing and the twin
/// fields separately). Never allocates.
void fill_period(const ChairController& controller, const StepReport& report,
                 const SensorSample& sample, bool sample_ok, const MotionCommand* command,
                 PeriodRecord* r) noexcept;

/// One channel of the record: its spec and how it is read from a PeriodRecord.
struct RecordChannel {
  const char* name;
  const char* unit;
  flightlog::ChannelType type;
  double (*get)(const PeriodRecord&);
};

/// The chair's channels, in record order.
std::span<const RecordChannel> runtime_channels() noexcept;
/// The chair's channels followed by the twin's ground truth and plant channels.
std::span<const RecordChannel> twin_channels() noexcept;

/// What the header says about the run: who wrote it and with which configuration.
struct LogIdentity {
  std::string source;       ///< "runtime", "twin", "twin-sil" or "twin-hil".
  std::string config_name;  ///< The configuration's file name.
  std::string config_text;  ///< Its text (runtime YAML, or the twin's scenario YAML).
  std::string law;
  control::GainSet gains{};     ///< The resolved gains the law runs with.
  std::string gains_file_text;  ///< A gains file applied on top, empty when none.
  double rate_hz = 200.0;
  std::vector<flightlog::LogMeta> extra;  ///< More entries (backend, model, seed, ...).
};

/// The header entries for id: build_id, source, created_utc, law, rate_hz, config_name,
/// config, config_blake2b256, gains, gains_blake2b256, gains_file (when given), then extra.
std::vector<flightlog::LogMeta> header_meta(const LogIdentity& id);

/// The identity of the runtime with configuration config (source "runtime").
LogIdentity runtime_identity(const RuntimeConfig& config);

/// The hexadecimal BLAKE2b-256 (libsodium crypto_generichash) of text.
std::string blake2b256_hex(const std::string& text);

/// This build's identifier: "<version>+g<commit>[.dirty]" (set when CMake configured).
const char* build_id() noexcept;

/// Packs PeriodRecords into a flight log through a LogWriter.
class FlightRecorder {
 public:
  /// Opens target (file or directory) with channels (runtime_channels() or twin_channels()).
  /// Set-up only; false and *error on failure.
  bool open(const std::string& target, const LogIdentity& id,
            std::span<const RecordChannel> channels, const flightlog::WriterOptions& options,
            std::string* error);
  /// Records one period; the supervisor's events (fault bits raised and cleared since the
  /// previous record) are derived here. Never allocates, blocks or waits on the disk.
  void record(PeriodRecord r) noexcept;
  /// Drains and closes the log.
  void close() { writer_.close(); }
  bool is_open() const noexcept { return writer_.is_open(); }
  const flightlog::LogWriter& writer() const noexcept { return writer_; }

 private:
  flightlog::LogWriter writer_;
  std::span<const RecordChannel> channels_;
  std::vector<std::uint8_t> payload_;
  std::uint32_t last_faults_ = 0;
};

}  // namespace wheeltwin::runtime
