// What a run directory holds, loaded for rendering: time series, replay states, summary and
// road description.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/render/csv_table.hpp"

namespace wheeltwin::render {

/// A road patch from road.json ("vertices_m"): a polygon in the floor plane [m] and its road
/// condition.
struct RoadPatch {
  std::vector<double> xy_m;  ///< Polygon vertices x0, y0, x1, y1, ... [m].
  double theta = 1.0;        ///< LuGre road condition (1 dry, larger is more slippery).
};

/// A ramp or obstacle footprint from road.json ("ramps" / "obstacles": [{"footprint_m":
/// [[x, y], ...], "appear_s": t, ...}]); other fields of the entry are ignored here.
struct Outline {
  std::vector<double> xy_m;  ///< Polygon vertices x0, y0, ... [m].
  double appear_s = 0.0;     ///< Run time it appears [s] (0: there from the start).
};

/// One run directory loaded for rendering.
struct RunRecord {
  std::filesystem::path dir;
  CsvTable timeseries;          ///< timeseries.csv (t_s first).
  CsvTable replay;              ///< replay.csv: t_s, qpos_0 ... qpos_{nq-1}.
  std::filesystem::path model;  ///< MJCF from summary.json "model".
  std::string controller;       ///< summary.json "controller" (empty if absent).
  std::string scenario;         ///< summary.json "scenario"."name" (empty if absent).
  std::vector<RoadPatch> patches;
  std::vector<Outline> ramps;
  std::vector<Outline> obstacles;
};

/// Columns timeseries.csv must have for rendering (HUD, ghost, traces).
const std::vector<std::string>& required_timeseries_columns();

/// Loads a run directory: timeseries.csv, replay.csv and summary.json are required,
/// road.json is optional. `model_override`, when not empty, replaces summary.json's model.
/// Returns false with an error naming the file and the problem.
bool load_run(const std::filesystem::path& dir, RunRecord& out, std::string& error,
              const std::filesystem::path& model_override = {});

}  // namespace wheeltwin::render
