#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

const char* to_string(Status status) noexcept {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kSaturated:
      return "saturated";
    case Status::kNonFiniteInput:
      return "non_finite_input";
    case Status::kStaleInput:
      return "stale_input";
    case Status::kNotReady:
      return "not_ready";
    case Status::kInvalidParameter:
      return "invalid_parameter";
    case Status::kNumericalFailure:
      return "numerical_failure";
    case Status::kUnknownLaw:
      return "unknown_law";
    case Status::kMissingOracle:
      return "missing_oracle";
  }
  return "unknown_status";
}

}  // namespace wheeltwin::control
