// Rules across a scenario's keys that keep a run's work bounded and its checks meaningful:
// the number of physics steps, of logged rows, and expectation windows inside the run.
#pragma once

#include <yaml-cpp/yaml.h>

#include "wheeltwin/scenario/scenario.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {

/// Most physics steps of one run (duration_s / physics.timestep_s): 1 ms steps over the
/// longest run of 3600 s are 3.6e6; ten times that is the cap.
inline constexpr double kMaxPhysicsSteps = 3.6e7;
/// Most rows of one run's timeseries.csv (log.rate_hz * duration_s): 100 Hz over 10000 s.
inline constexpr double kMaxLogRows = 1e6;

/// Records in log every rule of s that these bounds break, located at the key that was given
/// (root is the scenario's top-level mapping).
void check_run_bounds(const Scenario& s, const YAML::Node& root, IssueLog& log);

}  // namespace wheeltwin::scenario
