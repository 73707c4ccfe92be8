// The last word on a run that finished without a numerical failure: it is `ok` only when its
// outputs can be trusted. A controller that reported errors in most of its periods never drove
// the chair, and a non-finite value in the log or the metrics is no measurement; such a run
// becomes `error` with the cause.
#pragma once

#include "wheeltwin/run/run_scenario.hpp"

namespace wheeltwin::run {

/// Share of control periods with an error above which a run is not ok [-].
inline constexpr double kMaxControlErrorShare = 0.5;

/// When r is ok but the controller reported errors in more than kMaxControlErrorShare of its
/// periods (at rate_hz over r.t_end_s), or a logged row or a metric of r is not finite, sets r
/// to error with the cause. Errors that began at or after fault_onset_s (the earliest injected
/// fault; NaN without faults) are the safe stop the fault asks for, not a failed run: the share
/// rule then does not apply. Leaves any other status alone.
void apply_verdict(RunResult& r, double rate_hz, double first_error_t_s, double fault_onset_s);

}  // namespace wheeltwin::run
