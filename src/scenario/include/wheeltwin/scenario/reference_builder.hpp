// Turns a scenario's reference block into a trajectory of the controller library.
#pragma once

#include <memory>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/trajectory/trajectory_error.hpp"
#include "wheeltwin/scenario/reference_spec.hpp"

namespace wheeltwin::scenario {

/// Builds the trajectory of spec; initial is the chair's initial pose (the default start of
/// the types that start where the chair stands). Errors name the segment or piece and the rule.
control::TrajectoryResult<std::unique_ptr<control::ReferenceTrajectory>> build_reference(
    const ReferenceSpec& spec, const Pose2& initial);

}  // namespace wheeltwin::scenario
