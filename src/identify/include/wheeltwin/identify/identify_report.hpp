// The outputs of `wheeltwin identify`: params.json (the fitted values with their intervals),
// overlay.yaml (the scenario keys that make a scenario run the calibrated twin), tyre.yaml
// (a tyre file with the fitted friction, when a tyre parameter was fitted), report.json and
// report.html (the fit, its figures per segment, the held-out comparison).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/identify/fit.hpp"

namespace wheeltwin::identify {

/// What the report says besides the fit.
struct ReportContext {
  std::vector<std::string> logs, holdout_logs;
  FitOptions options;
  double holdout_segment_s = 30.0;
  std::vector<HoldoutSegment> holdout;
  std::vector<Derived> derived;
  const scenario::TyreSpec* tyre = nullptr;  ///< The logs' tyre (for tyre.yaml).
};

/// Writes params.json, overlay.yaml, tyre.yaml (when a tyre parameter is fitted and
/// identifiable), report.json and report.html into dir (created). Throws std::runtime_error
/// on I/O failure.
void write_identify_outputs(const std::filesystem::path& dir, const FitResult& fit,
                            const std::vector<FitLog>& logs, const ReportContext& context);

}  // namespace wheeltwin::identify
