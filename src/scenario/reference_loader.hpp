// Reading the `reference` block (and poses) of a scenario.
#pragma once

#include "wheeltwin/scenario/reference_spec.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {

/// Reads {x_m, y_m, heading_deg|heading_rad} at parent[key].
Pose2 read_pose_node(MapReader& parent, const std::string& key);

/// Reads and validates `reference` from the scenario's top-level mapping, then builds the
/// trajectory so that bad geometry or infeasible limits are reported here, located at the
/// reference block, naming the segment and the rule. initial is the chair's initial pose. The
/// built reference is evaluated over [0, duration_s]: a non-finite value or a speed above the
/// chair's limits is an error at the reference block.
ReferenceSpec read_reference(MapReader& scenario_root, const Pose2& initial, double duration_s);

}  // namespace wheeltwin::scenario
