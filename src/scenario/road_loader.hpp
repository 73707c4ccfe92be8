// Reading the `road` block of a scenario.
#pragma once

#include "scenario/road_spec.hpp"
#include "scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {

/// Reads and validates `road` from the scenario's top-level mapping (absent: defaults).
RoadSpec read_road(MapReader& scenario_root);

}  // namespace wheeltwin::scenario
