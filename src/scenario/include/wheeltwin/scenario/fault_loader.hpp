// Reading the `faults` list of a scenario and the catalog of the faults the twin can inject:
// every target (what breaks), its channels (which part), its kinds (how it breaks) and the
// parameters of each kind with their defaults and ranges.
#pragma once

#include <string>
#include <vector>

#include "wheeltwin/scenario/deploy_spec.hpp"
#include "wheeltwin/scenario/fault_spec.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {

/// One numeric parameter of a fault kind.
struct FaultParamSpec {
  std::string name;      ///< Key in the fault entry, e.g. "delay_s".
  double default_value;  ///< Value when absent; NaN: optional, absent from FaultSpec::params.
  double min_value;      ///< Smallest allowed value.
  double max_value;      ///< Largest allowed value.
  bool min_exclusive;    ///< True: the value must be above min_value.
};

/// One way a target can break.
struct FaultKindSpec {
  std::string kind;                    ///< e.g. "stuck".
  std::vector<FaultParamSpec> params;  ///< Its parameters.
};

/// Something that can break.
struct FaultTargetSpec {
  std::string target;                 ///< e.g. "encoder".
  std::vector<std::string> channels;  ///< Allowed channels; the first ("all") is the default.
  std::vector<FaultKindSpec> kinds;   ///< Allowed kinds.
};

/// Every target, channel, kind and parameter the loader accepts and the injector implements
/// (docs/faults.md defines each).
const std::vector<FaultTargetSpec>& fault_catalog();

/// Reads and validates `faults` from the scenario's top-level mapping (absent: none): each
/// entry {target, channel, kind, start_s, duration_s, ...params}; unknown targets, channels,
/// kinds and parameters name the allowed ones; times must be non-negative and start before
/// duration_s (the run's length); a non-empty list needs deploy.mode sil or hil. Issues go
/// to the root's IssueLog.
std::vector<FaultSpec> read_faults(MapReader& scenario_root, const DeploySpec& deploy,
                                   double duration_s);

}  // namespace wheeltwin::scenario
