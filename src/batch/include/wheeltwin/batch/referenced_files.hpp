// What `validate` checks beyond the scenario text: the files a scenario references are loaded
// as a run would load them (the MJCF model with the chair's bodies, the deploy configuration
// with its safety rules), and each failure is located at the scenario's key.
#pragma once

#include <string>
#include <vector>

#include "wheeltwin/batch/run_plan.hpp"

namespace wheeltwin::batch {

/// One message per referenced file of plan that a run would fail to load, worded
/// "scenario:line:column: key = path: error". Each distinct file is loaded once.
std::vector<std::string> referenced_file_errors(const RunPlan& plan);

}  // namespace wheeltwin::batch
