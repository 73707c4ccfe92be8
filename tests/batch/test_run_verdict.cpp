// When a run may say ok: not when its controller erred in most periods (unless a fault made it
// stop), not when a logged value or a core metric is not finite.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "wheeltwin/run/run_verdict.hpp"

namespace wheeltwin::run {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

RunResult finished(long errors) {
  RunResult r;
  r.t_end_s = 10.0;  // 2000 periods at 200 Hz
  r.control_errors = errors;
  return r;
}

TEST(RunVerdict, ControllerErringInMostPeriodsIsAnErrorNotOk) {
  RunResult r = finished(2001);
  apply_verdict(r, 200.0, 0.0, kNaN);
  EXPECT_EQ(r.status, RunStatus::kError);
  EXPECT_NE(r.cause.find("2001 of 2000 control periods"), std::string::npos) << r.cause;
  RunResult half = finished(1000);
  apply_verdict(half, 200.0, 0.0, kNaN);
  EXPECT_EQ(half.status, RunStatus::kOk);
}

TEST(RunVerdict, ErrorsOfTheSafeStopAfterAFaultKeepTheRunOk) {
  RunResult r = finished(1400);
  apply_verdict(r, 200.0, 3.0, 3.0);
  EXPECT_EQ(r.status, RunStatus::kOk) << r.cause;
  RunResult before = finished(1400);
  apply_verdict(before, 200.0, 1.0, 3.0);
  EXPECT_EQ(before.status, RunStatus::kError);
}

TEST(RunVerdict, NonFiniteLoggedReferenceOrMetricIsAnError) {
  RunResult r = finished(0);
  r.recorder.reserve(2, 0);
  Row row;
  row.t_s = 0.5;
  row.ref.eta.x() = kInf;
  r.recorder.record(row);
  apply_verdict(r, 200.0, -1.0, kNaN);
  EXPECT_EQ(r.status, RunStatus::kError);
  EXPECT_EQ(r.cause, "non-finite reference speed logged at t = 0.5 s");
  RunResult m = finished(0);
  m.metrics.rms_position_error_m = kInf;
  apply_verdict(m, 200.0, -1.0, kNaN);
  EXPECT_EQ(m.status, RunStatus::kError);
  EXPECT_EQ(m.cause, "non-finite metric rms_position_error_m");
}

TEST(RunVerdict, OtherStatusesAreLeftAlone) {
  RunResult r = finished(2000);
  r.status = RunStatus::kDiverged;
  r.metrics.rms_position_error_m = kNaN;
  apply_verdict(r, 200.0, 0.0, kNaN);
  EXPECT_EQ(r.status, RunStatus::kDiverged);
}

}  // namespace
}  // namespace wheeltwin::run
