#include "run/run_verdict.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace wheeltwin::run {
namespace {

// the first logged quantity of a row that is not finite; nullptr when all are
const char* non_finite_field(const Row& row) {
  if (!row.ref.pose.allFinite()) return "reference pose";
  if (!row.ref.eta.allFinite()) return "reference speed";
  if (!row.ref_C.allFinite()) return "reference centre of mass";
  if (!row.pose_C.allFinite() || !row.pose_P.allFinite()) return "chair pose";
  if (!std::isfinite(row.pos_err_m) || !row.error.allFinite()) return "tracking error";
  if (!row.eta.allFinite() || !row.wheel_speed_radps.allFinite()) return "chair speed";
  if (!row.torque_Nm.allFinite()) return "torque";
  return nullptr;
}

// the first metric every ok run defines that is not finite; nullptr when all are
const char* non_finite_metric(const Metrics& m) {
  const std::pair<const char*, double> all[] = {
      {"rms_position_error_m", m.rms_position_error_m},
      {"max_position_error_m", m.max_position_error_m},
      {"final_position_error_m", m.final_position_error_m},
      {"rms_heading_error_rad", m.rms_heading_error_rad},
      {"max_heading_error_rad", m.max_heading_error_rad},
      {"control_energy_J", m.control_energy_J},
      {"peak_torque_Nm", m.peak_torque_Nm}};
  for (const auto& [name, v] : all) {
    if (!std::isfinite(v)) return name;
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
  for (const Row& row : r.recorder.rows()) {
    if (const char* field = non_finite_field(row)) {
      r.status = RunStatus::kError;
      r.cause = std::string("non-finite ") + field + " logged at t = " + g(row.t_s) + " s";
      return;
    }
  }
  if (const char* metric = non_finite_metric(r.metrics)) {
    r.status = RunStatus::kError;
    r.cause = std::string("non-finite metric ") + metric;
  }
}

}  // namespace wheeltwin::run
