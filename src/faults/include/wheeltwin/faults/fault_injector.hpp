// Fault injection for the deployed twin (SIL or HIL): the hook that the twin's loop calls
// once per control period, composed of the faults a scenario's `faults:` list asks for.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "wheeltwin/deploy/fault_hook.hpp"
#include "wheeltwin/scenario/fault_spec.hpp"

namespace wheeltwin::faults {

/// Builds the hook that applies every fault of the list, in list order, each period.
/// The faults must have been validated by the scenario loader (fault_loader.hpp); seed is
/// the scenario's seed, and the same list and seed give bit-identical faults. Returns
/// nullptr for an empty list. Allocates here, never in apply().
std::unique_ptr<deploy::FaultHook> make_fault_hook(const std::vector<scenario::FaultSpec>& faults,
                                                   std::uint64_t seed);

}  // namespace wheeltwin::faults
