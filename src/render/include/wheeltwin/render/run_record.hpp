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

/// A ramp or obstacle from road.json ("ramps" / "obstacles": [{"footprint_m": [[x, y], ...],
/// "appear_s": t, ...}]): its footprint, and the sizes that make it a solid in 3-D (absent
/// sizes are 0: the footprint is then drawn as an outline only).
struct Outline {
  std::vector<double> xy_m;     ///< Footprint polygon vertices x0, y0, ... [m].
  double appear_s = 0.0;        ///< Run time it appears [s] (0: there from the start).
  double x_m = 0.0, y_m = 0.0;  ///< Obstacle centre, or the ramp's foot (centre of its width) [m].
  double heading_rad = 0.0;     ///< Obstacle yaw, or the ramp's uphill direction [rad].
  double height_m = 0.0;        ///< Obstacle height [m] (obstacles).
  double angle_rad = 0.0;       ///< Inclination [rad] (ramps).
  double length_m = 0.0;        ///< Length along the slope [m] (ramps).
  double width_m = 0.0;         ///< Width [m] (ramps).
  double top_length_m = 0.0;    ///< Flat top after the slope [m] (ramps).
};

/// One run directory loaded for rendering.
struct RunRecord {
  std::filesystem::path dir;
  CsvTable timeseries;          ///< timeseries.csv (t_s first).
  CsvTable replay;              ///< replay.csv: t_s, qpos_0 ... qpos_{nq-1}.
  std::filesystem::path model;  ///< MJCF from summary.json "model".
  std::string controller;       ///< summary.json "controller" (empty if absent).
  std::string scenario;         ///< summary.json "scenario"."name" (empty if absent).
  double base_theta = 1.0;      ///< road.json "theta": the road outside every patch.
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
