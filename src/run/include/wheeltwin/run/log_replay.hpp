// Replay of a flight log in the twin (`wheeltwin replay`): the run the log describes is
// rebuilt from its header (the scenario and configuration it ran), then driven open loop by
// the logged actuation or closed loop by the logged reference through the same controller
// build, and the replay's own flight log is compared with the original, period by period.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/deploy/logged_actuation_driver.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/runtime/log_reader.hpp"
#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::run {

namespace flightlog = runtime::flightlog;

/// How to replay.
struct ReplayOptions {
  bool closed_loop = false;  ///< false: the logged actuation drives the plant.
  std::string model;         ///< A model file instead of the scenario's (empty: the scenario's).
  std::string scenario;      ///< A scenario for logs that carry none (the chair's runtime).
  double segment_s = 10.0;   ///< Length of the comparison's segments [s].
};

/// The run a log describes, as the twin rebuilds it.
struct LoggedRun {
  scenario::Scenario scenario;
  std::string source;     ///< The header's source: twin, twin-sil, twin-hil, runtime.
  bool deployed = false;  ///< The log's actuation is PWM (SIL, HIL, runtime).
  double rate_hz = 200.0;
  std::vector<std::string> warnings;  ///< E.g. another build wrote the log.
};

/// Reads a log's files (rotated segments in order) into one LogData; what a reader should be
/// told (damaged places, a cut last file) is appended to warnings. Throws LogError naming the
/// file.
flightlog::LogData read_log_files(const std::vector<std::string>& files,
                                  std::vector<std::string>& warnings);

/// Rebuilds the scenario of log (its header's scenario text, resolved against the file it
/// came from), with options.model and options.scenario applied. Throws std::runtime_error
/// naming the log and the rule when it cannot be replayed.
LoggedRun logged_run(const flightlog::LogData& log, const std::string& log_name,
                     const ReplayOptions& options);

/// A reference taken from a log, period by period (zero-order hold between control instants).
class LoggedReference final : public control::ReferenceTrajectory {
 public:
  enum class From {
    kReference,  ///< The ref_* channels (plain twin logs: what the law tracked).
    kCommand,    ///< The host's command speeds, integrated from start_pose as the runtime does.
    kPath,       ///< The logged path itself (true_* when finite, else est_*): the ghost of an
                 ///< open-loop replay, against which its errors are measured.
  };
  LoggedReference(const flightlog::LogData& log, double rate_hz, From from,
                  const Eigen::Vector3d& start_pose);
  control::Reference at(double t_s) const noexcept override;
  double duration_s() const noexcept override { return static_cast<double>(rows_.size()) / rate_; }

 private:
  std::vector<control::Reference> rows_;
  double rate_;
};

/// The logged actuation of every period (PWM for deployed logs, wheel torque for plain ones).
deploy::LoggedActuation logged_actuation(const flightlog::LogData& log, bool deployed);

/// Sim-vs-log error of one quantity over one segment.
struct ErrorStat {
  double rms = 0.0, max = 0.0;
  long samples = 0;
};

/// The comparison over one segment [t0_s, t1_s).
struct SegmentErrors {
  double t0_s = 0.0, t1_s = 0.0;
  ErrorStat position_m, heading_rad, speed_mps, yaw_rate_radps, wheel_speed_radps, current_A;
};

/// The whole comparison.
struct ReplayComparison {
  std::string pose_channels;  ///< "true" (twin logs) or "est" (the chair's estimate).
  std::vector<SegmentErrors> segments;
  SegmentErrors overall;
  std::vector<std::vector<double>> rows;  ///< Per period: t, log x y th v w, sim x y th v w, |dp|.
};

/// Compares replayed with logged period by period over their common records.
ReplayComparison compare_logs(const flightlog::LogData& logged, const flightlog::LogData& replayed,
                              double segment_s);

/// Replays log into out_dir: the run outputs (docs/outputs.md) of the replay, its flight log
/// replay.wtlog, replay_compare.csv, replay_segments.csv, replay.json and (figures)
/// fig_replay.png. Returns the run's result; throws std::runtime_error on bad input or I/O.
struct ReplayOutcome {
  LoggedRun run;
  RunResult result;
  ReplayComparison comparison;
};
ReplayOutcome replay_log(const flightlog::LogData& log, const std::string& log_name,
                         const ReplayOptions& options, const std::filesystem::path& out_dir);

}  // namespace wheeltwin::run
