#include "wheeltwin/batch/stability_suite.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "wheeltwin/common/lossless_number.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"

namespace wheeltwin::batch {

namespace fs = std::filesystem;

namespace {

std::string text_of(double v) {
  std::string out;
  common::append_lossless(out, v);
  return out;
}

// a segment in the floor plane [m]
struct Segment {
  double ax, ay, bx, by;
};

double distance(const Segment& s, double x, double y) {
  const double dx = s.bx - s.ax, dy = s.by - s.ay;
  const double len2 = dx * dx + dy * dy;
  const double u = len2 > 0 ? std::clamp(((x - s.ax) * dx + (y - s.ay) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(s.ax + u * dx - x, s.ay + u * dy - y);
}

// the world segment from local (u0, v0) to (u1, v1) of a frame at (x, y) turned by heading
Segment local_segment(double x, double y, double heading, double u0, double v0, double u1,
                      double v1) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {x + c * u0 - s * v0, y + s * u0 + c * v0, x + c * u1 - s * v1, y + s * u1 + c * v1};
}

// the four sides of the rectangle [u0, u1] x [-hw, hw] of that frame
void add_rectangle(std::vector<Segment>& out, double x, double y, double heading, double u0,
                   double u1, double hw) {
  out.push_back(local_segment(x, y, heading, u0, -hw, u1, -hw));
  out.push_back(local_segment(x, y, heading, u1, -hw, u1, hw));
  out.push_back(local_segment(x, y, heading, u1, hw, u0, hw));
  out.push_back(local_segment(x, y, heading, u0, hw, u0, -hw));
}

// every step edge of the road: obstacle sides, ramp feet, crests and ends
std::vector<Segment> step_edges(const scenario::RoadSpec& road) {
  std::vector<Segment> out;
  for (const scenario::ObstacleSpec& o : road.obstacles)
    add_rectangle(out, o.x_m, o.y_m, o.heading_rad, -0.5 * o.size_x_m, 0.5 * o.size_x_m,
                  0.5 * o.size_y_m);
  for (const scenario::RampSpec& r : road.ramps) {
    const double run = r.length_m * std::cos(r.angle_rad);
    add_rectangle(out, r.x_m, r.y_m, r.heading_rad, 0.0, run + r.top_length_m, 0.5 * r.width_m);
    out.push_back(
        local_segment(r.x_m, r.y_m, r.heading_rad, run, -0.5 * r.width_m, run, 0.5 * r.width_m));
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_text(const fs::path& path, const std::string& text) {
  run::write_file_atomic(path, text);
}

}  // namespace

Values stability_overrides(const fs::path& config, const fs::path& gains_file) {
  const fs::path file = config.empty() ? deploy::default_config_path() : fs::absolute(config);
  runtime::RuntimeConfig c = runtime::load_config(file.string());
  if (!gains_file.empty()) runtime::apply_gains_file(fs::absolute(gains_file).string(), &c);
  Values v = {{"deploy.mode", "sil"},
              {"deploy.config", file.string()},
              {"controller.type", c.law},
              {"controller.rate_hz", text_of(c.loop.rate_hz)},
              {"controller.torque_limit_Nm", text_of(c.loop.torque_limit_Nm)},
              {"controller.torque_rate_limit_Nmps", text_of(c.loop.torque_rate_limit_Nmps)}};
  for (std::size_t i = 0; i < c.gains.size(); ++i)
    v.emplace_back("controller.gains." + std::string(c.gains.name(i)), text_of(c.gains.value(i)));
  return v;
}

std::vector<std::array<bool, 4>> step_transitions(const scenario::RoadSpec& road,
                                                  const std::vector<run::Row>& rows,
                                                  const double wheel_radius_m[4]) {
  const std::vector<Segment> edges = step_edges(road);
  std::vector<std::array<bool, 4>> out(rows.size(), {false, false, false, false});
  if (edges.empty()) return out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int w = 0; w < 4; ++w) {
      const double x = rows[i].loads.wheel_xy_m(0, w), y = rows[i].loads.wheel_xy_m(1, w);
      for (const Segment& e : edges) {
        if (distance(e, x, y) <= wheel_radius_m[w] + kTransitionMargin_m) {
          out[i][static_cast<std::size_t>(w)] = true;
          break;
        }
      }
    }
  }
  return out;
}

run::LoadTrace load_trace(const run::RunResult& r, const scenario::Scenario& s,
                          const model::ChairModel& plant) {
  run::LoadTrace tr;
  // the test's phase: from expect.from_s on (the rows before, e.g. a start, do not count)
  const auto& all = r.recorder.rows();
  std::size_t first = 0;
  while (first < all.size() && all[first].t_s + 1e-9 < s.expect.from_s) ++first;
  const std::vector<run::Row> rows(all.begin() + static_cast<std::ptrdiff_t>(first), all.end());
  tr.t_s.reserve(rows.size());
  for (const run::Row& row : rows) {
    tr.t_s.push_back(row.t_s);
    const auto& w = row.loads.wheel_N;
    tr.wheel_N.push_back({w[0], w[1], w[2], w[3]});
    tr.anti_tip_N.push_back({row.loads.anti_tip_N[0], row.loads.anti_tip_N[1]});
  }
  const mjModel* m = plant.model.get();
  const model::ChairIds& ids = plant.ids;
  const int geoms[4] = {ids.wheel_geom[0], ids.wheel_geom[1], ids.caster_geom[0],
                        ids.caster_geom[1]};
  double radius[4];
  for (int i = 0; i < 4; ++i) radius[i] = geoms[i] >= 0 ? m->geom_size[3 * geoms[i]] : 0.0;
  tr.transition = step_transitions(s.road, rows, radius);
  tr.tipped = r.status == run::RunStatus::kTipped;
  return tr;
}

void write_stability_table(const std::vector<StabilityRow>& rows, const fs::path& out) {
  std::ostringstream csv, md;
  nlohmann::json j = nlohmann::json::array();
  csv << "test,variant,slope_deg,status,class,score,lifted_wheel,longest_lift_s,first_lift_t_s,"
         "min_load_N,min_load_t_s,min_load_wheel,anti_tip_time_s,peak_anti_tip_N,detail,run_dir,"
         "cause\n";
  md << "| test | variant | slope [deg] | class | score | lowest load [N] (wheel, t [s]) | longest "
        "lift [s] "
        "| anti-tip [s] | status |\n|---|---|---|---|---|---|---|---|---|\n";
  char buf[256];
  for (const StabilityRow& r : rows) {
    const run::LiftScore& s = r.score;
    const double longest =
        s.lifted_wheel >= 0 ? s.longest_lift_s[static_cast<std::size_t>(s.lifted_wheel)] : 0.0;
    const std::string lifted = s.lifted_wheel >= 0 ? run::kGroundWheelNames[s.lifted_wheel] : "";
    const std::string low = s.min_load_wheel >= 0 ? run::kGroundWheelNames[s.min_load_wheel] : "";
    csv << csv_field(r.test) << ',' << csv_field(r.variant) << ',' << text_of(r.slope_deg) << ','
        << r.status << ',' << csv_field(run::to_string(s.cls)) << ',' << run::lift_score(s.cls)
        << ',' << csv_field(lifted) << ',' << text_of(longest) << ',' << text_of(s.first_lift_t_s)
        << ',' << text_of(s.min_load_N) << ',' << text_of(s.min_load_t_s) << ',' << csv_field(low)
        << ',' << text_of(s.anti_tip_time_s) << ',' << text_of(s.peak_anti_tip_N) << ','
        << csv_field(s.detail) << ',' << csv_field(r.run_dir) << ',' << csv_field(r.cause) << '\n';
    std::snprintf(buf, sizeof buf,
                  "| %s | %s | %g | %s | %d | %.0f (%s, %.2f) | %.3f | %.3f | %s |\n",
                  r.test.c_str(), r.variant.empty() ? "-" : r.variant.c_str(), r.slope_deg,
                  run::to_string(s.cls), run::lift_score(s.cls), s.min_load_N, low.c_str(),
                  s.min_load_t_s, longest, s.anti_tip_time_s, r.status.c_str());
    md << buf;
    j.push_back({{"test", r.test},
                 {"variant", r.variant},
                 {"file", r.file},
                 {"slope_deg", r.slope_deg},
                 {"status", r.status},
                 {"cause", r.cause},
                 {"class", run::to_string(s.cls)},
                 {"score", run::lift_score(s.cls)},
                 {"lifted_wheel", lifted},
                 {"longest_lift_s", longest},
                 {"first_lift_t_s", s.first_lift_t_s},
                 {"min_load_N", s.min_load_N},
                 {"min_load_t_s", s.min_load_t_s},
                 {"min_load_wheel", low},
                 {"anti_tip_time_s", s.anti_tip_time_s},
                 {"peak_anti_tip_N", s.peak_anti_tip_N},
                 {"detail", s.detail},
                 {"run_dir", r.run_dir}});
  }
  write_text(out / "stability.csv", csv.str());
  write_text(out / "stability.md", md.str());
  write_text(out / "stability.json", j.dump(2) + "\n");
}

std::vector<std::size_t> worst_rows(const std::vector<StabilityRow>& rows, std::size_t n) {
  std::vector<std::size_t> idx(rows.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    const run::LiftScore& x = rows[a].score;
    const run::LiftScore& y = rows[b].score;
    if (x.cls != y.cls) return run::lift_score(x.cls) < run::lift_score(y.cls);
    const double lx =
        x.lifted_wheel >= 0 ? x.longest_lift_s[static_cast<std::size_t>(x.lifted_wheel)] : 0;
    const double ly =
        y.lifted_wheel >= 0 ? y.longest_lift_s[static_cast<std::size_t>(y.lifted_wheel)] : 0;
    if (lx != ly) return lx > ly;
    return x.min_load_N < y.min_load_N;
  });
  idx.resize(std::min(n, idx.size()));
  return idx;
}

}  // namespace wheeltwin::batch
