// Flight logs prepared for identification and their segments (multiple shooting): each
// segment is replayed open loop (the logged actuation through the twin's motor model, the
// replay's own code path) from the logged state at its first record, so an error in one
// segment never carries into the next.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "wheeltwin/identify/params.hpp"
#include "wheeltwin/run/log_replay.hpp"

namespace wheeltwin::identify {

/// The channels compared per record, in residual order.
inline constexpr int kResidualChannels = 9;
inline constexpr const char* kResidualNames[kResidualChannels] = {
    "x_m",           "y_m",           "th_rad",      "v_mps",      "w_radps",
    "wheel_r_radps", "wheel_l_radps", "current_r_A", "current_l_A"};

/// One log, ready to be replayed segment by segment.
struct FitLog {
  std::string name;
  run::flightlog::LogData data;
  run::LoggedRun run;                 ///< The scenario the log ran, rebuilt from its header.
  Nominal nominal;                    ///< The twin's values of the parameters.
  control::PlatformParams platform;   ///< The unmodified model's platform (r, R).
  runtime::MotorParams motor{};       ///< The configured motor model (deployed logs).
  deploy::LoggedActuation actuation;  ///< The whole log's actuation.
  std::string pose_channels;          ///< "true" (twin logs) or "est" (the chair's estimate).
  int ch[kResidualChannels] = {};     ///< Logged channel of each residual (-1: absent).
  std::vector<std::string> warnings;  ///< Another build, a cut file, lost records.
};

/// Reads the files of one log (rotated segments in order) and prepares it. against is
/// "auto" (the twin's truth where the log has it, else the chair's estimate), "true" or
/// "est". The fit starts from the nominal twin: the log scenario's plant section is dropped
/// (with a warning when it had one) and a non-empty tyre (a models/tyres name or a file)
/// replaces its road.tyre. A non-empty scenario_file gives the scenario of a log that carries
/// none (the chair's runtime), as `replay --scenario` does. Throws std::runtime_error (or
/// LogError) naming the file and the rule.
FitLog prepare_log(const std::vector<std::string>& files, const std::string& against,
                   const std::string& tyre = "", const std::string& scenario_file = "");

/// The warm-up of a segment's rollout that starts in motion [s].
inline constexpr double kDefaultWarmup_s = 1.0;

/// A segment: records [k0, k1) of logs[log].
struct Segment {
  std::size_t log = 0, k0 = 0, k1 = 0;
};

/// Cuts every log into segments of segment_s [s] (the last one of a log kept when at least
/// half as long).
std::vector<Segment> make_segments(const std::vector<FitLog>& logs, double segment_s);

/// The records of a segment compared: every stride-th after its first.
std::size_t compared_records(const Segment& seg, std::size_t stride);

/// What one rollout gave at each compared record: the simulated channel values and the logged
/// ones (NaN where the log or the twin has none).
struct Rollout {
  std::vector<std::array<double, kResidualChannels>> sim, logged;
  std::vector<double> t_s;  ///< Log time of each compared record [s].
};

/// Replays seg of log with the parameters defs set to values, from the logged state at its
/// first record; a segment that starts in motion is warmed up for warmup_s [s] first (see
/// sim::StartMotion: the tyre bristles, wheel slip and casters take up the logged motion under
/// the actuation of the record before it). Returns false and sets *cause when the run fails
/// (diverged, tipped, set-up).
bool rollout(const FitLog& log, const Segment& seg, const std::vector<ParamDef>& defs,
             const double* values, std::size_t stride, Rollout& out, std::string* cause,
             double warmup_s = kDefaultWarmup_s);

}  // namespace wheeltwin::identify
