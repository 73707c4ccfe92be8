#include "wheeltwin/run/run_verdict.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "wheeltwin/run/summary_metrics.hpp"

namespace wheeltwin::run {
namespace {

// the first metric every ok run defines that is not finite; nullptr when all are
const char* non_finite_metric(const RunResult& r) {
  for (const SummaryMetric& m : summary_metrics()) {
    if (m.every_ok_run && !std::isfinite(m.value(r))) return m.name;
  }
  return nullptr;
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void apply_verdict(RunResult& r, double rate_hz, double first_error_t_s, double fault_onset_s) {
  if (r.status != RunStatus::kOk) return;
  const double periods = std::floor(r.t_end_s * rate_hz + 1e-9);
  const bool fault_made_them = first_error_t_s >= fault_onset_s - 1e-9;  // false for NaN onset
  if (periods > 0 && !fault_made_them &&
      static_cast<double>(r.control_errors) > kMaxControlErrorShare * periods) {
    r.status = RunStatus::kError;
    r.cause = "the controller reported errors in " + std::to_string(r.control_errors) + " of " +
              g(periods) + " control periods: it never drove the chair as asked";
    return;
  }
  if (const char* field = r.recorder.non_finite_field()) {
    r.status = RunStatus::kError;
    r.cause = std::string("non-finite ") + field +
              " logged at t = " + g(r.recorder.non_finite_t_s()) + " s";
    return;
  }
  if (const char* metric = non_finite_metric(r)) {
    r.status = RunStatus::kError;
    r.cause = std::string("non-finite metric ") + metric;
  }
}

}  // namespace wheeltwin::run
