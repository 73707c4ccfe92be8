// Reading a scenario's `sensors` block: the model (chair | ideal) and overrides of any
// parameter of the chair model, each checked against its allowed range.
#pragma once

#include <string>
#include <vector>

#include "wheeltwin/scenario/sensor_spec.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {

/// One numeric parameter of the chair's sensor model, as the loader and the docs list it.
struct SensorParamSpec {
  const char* group;  ///< Sub-block, e.g. "gyro".
  const char* key;    ///< Key inside it, e.g. "bias_sigma_radps".
  double (*get)(const SensorSpec&) noexcept;
  void (*set)(SensorSpec&, double) noexcept;
  double min_value;    ///< Smallest allowed value.
  double max_value;    ///< Largest allowed value.
  bool min_exclusive;  ///< True: the value must be above min_value.
  bool whole;          ///< True: the value must be a whole number.
};

/// Every parameter of the chair model, in the order of docs/sensors.md.
const std::vector<SensorParamSpec>& sensor_parameters();

/// Reads and validates `sensors` from the scenario's top-level mapping (absent: the
/// default model with its datasheet parameters). Sample rates may not exceed the physics
/// rate 1/timestep_s; the ultrasound's min range must lie below its max. Issues go to the
/// root's IssueLog.
SensorSpec read_sensors(MapReader& scenario_root, double timestep_s);

}  // namespace wheeltwin::scenario
