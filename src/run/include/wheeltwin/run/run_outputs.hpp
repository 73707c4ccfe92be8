// The files of a run directory: timeseries.csv, replay.csv and summary.json. Each file is
// written to a temporary name and renamed, so a reader never sees a half-written file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "wheeltwin/run/run_scenario.hpp"

namespace wheeltwin::run {

/// The summary.json document of a run.
nlohmann::json summary_json(const scenario::Scenario& s, const RunResult& r);

/// Writes timeseries.csv, replay.csv, road.json and summary.json (last, so its presence
/// marks a complete run) into dir, creating it. A run that streamed its log has its two CSV
/// files renamed into place instead. Throws std::runtime_error naming the file on I/O failure.
void write_run_outputs(const std::filesystem::path& dir, const scenario::Scenario& s,
                       const RunResult& r);

/// Writes text to path atomically (temporary file in the same folder, then rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace wheeltwin::run
