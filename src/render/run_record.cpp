#include "wheeltwin/render/run_record.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "wheeltwin/common/timeseries_column_names.hpp"

namespace wheeltwin::render {

namespace {

namespace column = common::column;

// reads a polygon [[x, y], ...] into a flat list; false when malformed
bool read_polygon(const nlohmann::json& j, std::vector<double>& xy) {
  if (!j.is_array() || j.size() < 3) return false;
  for (const auto& p : j) {
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number()) return false;
    xy.push_back(p[0].get<double>());
    xy.push_back(p[1].get<double>());
  }
  return true;
}

// road.json as contact::road_json writes it: patches with vertices_m and theta, ramps and
// obstacles with footprint_m and their sizes, obstacles with appear_s; the base theta
bool load_road(const std::filesystem::path& file, RunRecord& out, std::string& error) {
  std::ifstream in(file);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = file.string() + ": not a JSON object";
    return false;
  }
  // each entry's polygon (at least 3 [x, y] points) under `key`, and an optional number
  auto polygon = [&](const char* list, std::size_t i, const nlohmann::json& e, const char* key,
                     std::vector<double>& xy) {
    if (e.is_object() && e.contains(key) && read_polygon(e[key], xy)) return true;
    error = file.string() + ": " + list + "[" + std::to_string(i) + "]." + key +
            " must be a list of at least 3 [x, y] points";
    return false;
  };
  auto number = [](const nlohmann::json& e, const char* key, double fallback) {
    return e.contains(key) && e[key].is_number() ? e[key].get<double>() : fallback;
  };
  out.base_theta = number(j, "theta", 1.0);
  if (j.contains("patches") && j["patches"].is_array()) {
    for (std::size_t i = 0; i < j["patches"].size(); ++i) {
      const auto& p = j["patches"][i];
      RoadPatch patch;
      if (!polygon("patches", i, p, "vertices_m", patch.xy_m)) return false;
      patch.theta = number(p, "theta", patch.theta);
      out.patches.push_back(std::move(patch));
    }
  }
  for (const auto& [key, list] :
       {std::pair{"ramps", &out.ramps}, std::pair{"obstacles", &out.obstacles}}) {
    if (!j.contains(key) || !j[key].is_array()) continue;
    for (std::size_t i = 0; i < j[key].size(); ++i) {
      Outline outline;
      if (!polygon(key, i, j[key][i], "footprint_m", outline.xy_m)) return false;
      const auto& e = j[key][i];
      outline.appear_s = number(e, "appear_s", 0.0);
      outline.x_m = number(e, "x_m", 0.0);
      outline.y_m = number(e, "y_m", 0.0);
      outline.heading_rad = number(e, "heading_rad", 0.0);
      outline.height_m = number(e, "height_m", 0.0);
      outline.angle_rad = number(e, "angle_rad", 0.0);
      outline.length_m = number(e, "length_m", 0.0);
      outline.width_m = number(e, "width_m", 0.0);
      outline.top_length_m = number(e, "top_length_m", 0.0);
      list->push_back(std::move(outline));
    }
  }
  return true;
}

}  // namespace

const std::vector<std::string>& required_timeseries_columns() {
  static const std::vector<std::string> cols = {
      column::t_s,         column::ref_x_m,  column::ref_y_m, column::ref_th_rad, column::ref_v_mps,
      column::ref_w_radps, column::x_m,      column::y_m,     column::th_rad,     column::v_mps,
      column::w_radps,     column::e_x_m,    column::e_y_m,   column::e_th_rad,   column::pos_err_m,
      column::tau_r_Nm,    column::tau_l_Nm, column::theta_r, column::theta_l};
  return cols;
}

bool load_run(const std::filesystem::path& dir, RunRecord& out, std::string& error,
              const std::filesystem::path& model_override) {
  out = RunRecord{};
  out.dir = dir;
  if (!std::filesystem::is_directory(dir)) {
    error = dir.string() + ": not a run directory";
    return false;
  }

  // time series and replay states
  if (!read_csv(dir / "timeseries.csv", out.timeseries, error)) return false;
  for (const auto& c : required_timeseries_columns()) {
    if (out.timeseries.find(c) < 0) {
      error = (dir / "timeseries.csv").string() + ": missing column " + c;
      return false;
    }
  }
  if (out.timeseries.find(column::t_s) != 0 || out.timeseries.rows() == 0) {
    error = (dir / "timeseries.csv").string() + ": needs t_s as first column and at least one row";
    return false;
  }
  if (!read_csv(dir / "replay.csv", out.replay, error)) return false;
  if (out.replay.find("t_s") != 0 || out.replay.cols() < 2 || out.replay.rows() == 0) {
    error = (dir / "replay.csv").string() + ": needs t_s, qpos_0, ... and at least one row";
    return false;
  }

  // summary: model, controller, scenario name
  const auto summary_file = dir / "summary.json";
  std::ifstream in(summary_file);
  if (!in) {
    error = summary_file.string() + ": cannot be opened";
    return false;
  }
  nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  if (s.is_discarded() || !s.is_object()) {
    error = summary_file.string() + ": not a JSON object";
    return false;
  }
  if (s.contains("controller") && s["controller"].is_string()) out.controller = s["controller"];
  if (s.contains("scenario") && s["scenario"].is_object() && s["scenario"].contains("name") &&
      s["scenario"]["name"].is_string())
    out.scenario = s["scenario"]["name"];
  if (!model_override.empty()) {
    out.model = model_override;
  } else if (s.contains("model") && s["model"].is_string()) {
    out.model = s["model"].get<std::string>();
  } else {
    error = summary_file.string() + ": no \"model\" path";
    return false;
  }

  // road description, when present
  if (std::filesystem::exists(dir / "road.json")) return load_road(dir / "road.json", out, error);
  return true;
}

}  // namespace wheeltwin::render
