// Fault injection: what a scenario's `faults:` list asks the twin to break, and when.
// Faults act between the twin and the chair runtime (deploy mode sil or hil); the catalog
// of targets, channels, kinds and parameters is fault_catalog() in fault_loader.hpp.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace wheeltwin::scenario {

/// Slack on fault onset and end comparisons, for periods accumulated in floating point [s].
inline constexpr double kFaultTimeEps_s = 1e-9;

/// True while t_s lies in the window [start_s, start_s + duration_s) [s].
constexpr bool in_fault_window(double t_s, double start_s, double duration_s) noexcept {
  return t_s >= start_s - kFaultTimeEps_s && t_s < start_s + duration_s - kFaultTimeEps_s;
}

/// One injected fault, validated, with every parameter of its kind present (defaults filled).
struct FaultSpec {
  std::string target;           ///< What breaks: "encoder", "ahrs", "range", "temperature",
                                ///< "command", "estop", "motor".
  std::string channel = "all";  ///< Which part of a sensor target, e.g. "right", "gyro".
  std::string kind;             ///< How it breaks, e.g. "off", "stuck", "garbage", "delayed".
  double start_s = 0.0;         ///< Onset, twin time [s].
  double duration_s = std::numeric_limits<double>::infinity();  ///< Length [s] (inf: to the end).
  std::map<std::string, double> params;                         ///< Kind-specific values.

  /// The kind-specific value name, or fallback when the fault has none.
  double param(const std::string& name, double fallback) const {
    const auto it = params.find(name);
    return it == params.end() ? fallback : it->second;
  }
  /// True while the fault acts at twin time t_s [s].
  bool active(double t_s) const noexcept { return in_fault_window(t_s, start_s, duration_s); }
};

/// Onset of the earliest fault [s]; NaN for an empty list. The run's stopping distance is
/// measured from here when the scenario has faults.
inline double earliest_fault_onset_s(const std::vector<FaultSpec>& faults) noexcept {
  double t = std::numeric_limits<double>::quiet_NaN();
  for (const FaultSpec& f : faults) t = std::fmin(t, f.start_s);  // fmin(NaN, x) is x
  return t;
}

}  // namespace wheeltwin::scenario
