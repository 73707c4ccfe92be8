#include "wheeltwin/render/run_record.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace wheeltwin::render {

namespace {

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

// road.json: patches with polygon and theta, ramps with polygon
bool load_road(const std::filesystem::path& file, RunRecord& out, std::string& error) {
  std::ifstream in(file);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = file.string() + ": not a JSON object";
    return false;
  }
  if (j.contains("patches")) {
    for (std::size_t i = 0; i < j["patches"].size(); ++i) {
      const auto& p = j["patches"][i];
      RoadPatch patch;
      if (!p.is_object() || !p.contains("polygon") || !read_polygon(p["polygon"], patch.xy_m)) {
        error = file.string() + ": patches[" + std::to_string(i) +
                "].polygon must be a list of at least 3 [x, y] points";
        return false;
      }
      if (p.contains("theta") && p["theta"].is_number()) patch.theta = p["theta"].get<double>();
      out.patches.push_back(std::move(patch));
    }
  }
  for (const auto& [key, list] :
       {std::pair{"ramps", &out.ramps}, std::pair{"obstacles", &out.obstacles}}) {
    if (!j.contains(key) || !j[key].is_array()) continue;
    for (const auto& r : j[key]) {
      Outline outline;
      if (r.is_object() && r.contains("polygon") && read_polygon(r["polygon"], outline.xy_m))
        list->push_back(std::move(outline));
    }
  }
  return true;
}

}  // namespace

const std::vector<std::string>& required_timeseries_columns() {
  static const std::vector<std::string> cols = {
      "t_s",       "ref_x_m",  "ref_y_m",  "ref_th_rad", "ref_v_mps", "ref_w_radps", "x_m",
      "y_m",       "th_rad",   "v_mps",    "w_radps",    "e_x_m",     "e_y_m",       "e_th_rad",
      "pos_err_m", "tau_r_Nm", "tau_l_Nm", "theta_r",    "theta_l"};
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
  if (out.timeseries.find("t_s") != 0 || out.timeseries.rows() == 0) {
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
