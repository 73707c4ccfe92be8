#include "scenario/road_loader.hpp"

#include <cmath>
#include <cstdlib>

namespace wheeltwin::scenario {
namespace {

namespace fs = std::filesystem;

// x, y pairs of a polygon: [[x, y], ...]
void read_vertices(const YAML::Node& n, const std::string& path, IssueLog& log, RoadPatch& patch) {
  if (!n.IsSequence() || n.size() < 3) {
    log.add(n, path, "must be a list of at least 3 [x, y] points");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node v = n[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (!v.IsSequence() || v.size() != 2) {
      log.add(v, at, "must be [x, y] in metres");
      continue;
    }
    try {
      patch.vertices_m.push_back({v[0].as<double>(), v[1].as<double>()});
    } catch (const YAML::Exception&) {
      log.add(v, at, "must be two numbers");
    }
  }
}

RoadPatch read_patch(const YAML::Node& n, const std::string& path, IssueLog& log) {
  RoadPatch p;
  MapReader r(n, path, log);
  p.name = r.string("name", path);
  p.theta = r.required_number("theta", greater_than(0.0));
  p.transition_m = r.number("transition_m", -1.0, any_finite());
  const bool rect = r.has("rect"), poly = r.has("polygon");
  if (rect == poly) {
    r.missing("rect", "give exactly one of rect {x_min_m, x_max_m, y_min_m, y_max_m} or polygon");
  } else if (rect) {
    MapReader b(r.node("rect"), r.child_path("rect"), log);
    const double x0 = b.required_number("x_min_m", any_finite());
    const double x1 = b.required_number("x_max_m", greater_than(x0));
    const double y0 = b.required_number("y_min_m", any_finite());
    const double y1 = b.required_number("y_max_m", greater_than(y0));
    b.done();
    p.vertices_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  } else {
    read_vertices(r.node("polygon"), r.child_path("polygon"), log, p);
  }
  r.done();
  return p;
}

RampSpec read_ramp(const YAML::Node& n, const std::string& path, IssueLog& log) {
  RampSpec q;
  MapReader r(n, path, log);
  q.x_m = r.number("x_m", q.x_m, any_finite());
  q.y_m = r.number("y_m", q.y_m, any_finite());
  q.heading_rad = r.angle("heading", false).value_or(0.0);
  q.angle_rad = r.angle("angle", true).value_or(q.angle_rad);
  if (!(q.angle_rad > 0.0 && q.angle_rad < 0.5)) r.missing("angle_deg", "must be in (0, 28.6) deg");
  q.length_m = r.number("length_m", q.length_m, greater_than(0.0));
  q.width_m = r.number("width_m", q.width_m, greater_than(0.0));
  q.top_length_m = r.number("top_length_m", q.top_length_m, at_least(0.0));
  r.done();
  return q;
}

ObstacleSpec read_obstacle(const YAML::Node& n, const std::string& path, IssueLog& log) {
  ObstacleSpec o;
  MapReader r(n, path, log);
  o.x_m = r.required_number("x_m", any_finite());
  o.y_m = r.required_number("y_m", any_finite());
  o.heading_rad = r.angle("heading", false).value_or(0.0);
  o.size_x_m = r.number("size_x_m", o.size_x_m, greater_than(0.0));
  o.size_y_m = r.number("size_y_m", o.size_y_m, greater_than(0.0));
  o.height_m = r.number("height_m", o.height_m, greater_than(0.0));
  o.appear_s = r.number("appear_s", o.appear_s, at_least(0.0));
  r.done();
  return o;
}

template <class T, class F>
std::vector<T> read_list(MapReader& r, const std::string& key, F read_one) {
  std::vector<T> out;
  if (!r.has(key)) return out;
  const YAML::Node n = r.node(key);
  if (!n.IsSequence()) {
    r.log().add(n, r.child_path(key), "must be a list");
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(read_one(n[i], r.child_path(key) + "[" + std::to_string(i) + "]", r.log()));
  return out;
}

}  // namespace

fs::path tyre_file(const std::string& name_or_path) {
  if (fs::is_regular_file(name_or_path)) return name_or_path;
  const char* env = std::getenv("WHEELTWIN_MODEL_DIR");
  const fs::path dir = env ? fs::path(env) : fs::path(WHEELTWIN_MODEL_DIR);
  return dir / "tyres" / (name_or_path + ".yaml");
}

TyreSpec load_tyre(const fs::path& file) {
  IssueLog log(file.string());
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    log.add_at(e.mark, "tyre", file.string(), std::string("cannot read: ") + e.what());
    log.throw_if_any();
  }
  TyreSpec t;
  MapReader r(root, "", log);
  t.name = r.required_string("name");
  t.source = r.required_string("source");
  control::lugre::Params& p = t.lugre.longitudinal;
  {
    MapReader l(r.node("lugre"), "lugre", log);
    p.sigma0_per_m = l.required_number("sigma0_per_m", greater_than(0.0));
    p.sigma1_s_per_m = l.required_number("sigma1_s_per_m", at_least(0.0));
    p.sigma2_s_per_m = l.required_number("sigma2_s_per_m", at_least(0.0));
    p.mu_c = l.required_number("mu_c", greater_than(0.0));
    p.mu_s = l.required_number("mu_s", at_least(p.mu_c));
    p.v_s_mps = l.required_number("v_s_mps", greater_than(0.0));
    t.lugre.sigma0_lat_per_m = l.number("sigma0_lat_per_m", p.sigma0_per_m, greater_than(0.0));
    t.lugre.sigma1_lat_s_per_m = l.number("sigma1_lat_s_per_m", p.sigma1_s_per_m, at_least(0.0));
    t.lugre.sigma2_lat_s_per_m = l.number("sigma2_lat_s_per_m", p.sigma2_s_per_m, at_least(0.0));
    t.bore_radius_m = l.number("bore_radius_m", t.bore_radius_m, at_least(0.0));
    l.done();
  }
  if (r.has("relaxation")) {
    MapReader x(r.node("relaxation"), "relaxation", log);
    t.carcass_stiffness_N_per_m =
        x.number("carcass_stiffness_N_per_m", t.carcass_stiffness_N_per_m, greater_than(0.0));
    t.slip_stiffness_N = x.number("slip_stiffness_N", t.slip_stiffness_N, greater_than(0.0));
    t.relaxation_min_speed_mps =
        x.number("min_speed_mps", t.relaxation_min_speed_mps, greater_than(0.0));
    x.done();
  }
  r.done();
  log.throw_if_any();
  return t;
}

RoadSpec read_road(MapReader& scenario_root) {
  RoadSpec road;
  MapReader r(scenario_root.node("road"), "road", scenario_root.log());
  road.contact = r.string("contact", road.contact, {"mujoco", "lugre", "relaxation"});
  road.friction = r.number("friction", road.friction, in_range(0.0, 10.0));
  road.theta = r.number("theta", road.theta, greater_than(0.0));
  road.transition_m = r.number("transition_m", road.transition_m, at_least(0.0));
  const std::string tyre = r.string("tyre", road.tyre.name);
  road.patches = read_list<RoadPatch>(r, "patches", read_patch);
  if (r.has("slope")) {
    MapReader s(r.node("slope"), r.child_path("slope"), r.log());
    road.slope_rad = s.angle("angle", true).value_or(0.0);
    if (std::abs(road.slope_rad) >= 0.5) s.missing("angle_deg", "must be below 28.6 deg");
    road.slope_heading_rad = s.angle("uphill_heading", false).value_or(0.0);
    s.done();
  }
  road.ramps = read_list<RampSpec>(r, "ramps", read_ramp);
  road.obstacles = read_list<ObstacleSpec>(r, "obstacles", read_obstacle);
  for (std::size_t i = 0; i < road.patches.size(); ++i) {
    if (road.patches[i].transition_m < 0.0) road.patches[i].transition_m = road.transition_m;
  }
  const bool tyre_given = r.has("tyre");
  r.done();
  if (road.contact != "mujoco" || tyre_given) road.tyre = load_tyre(tyre_file(tyre));
  return road;
}

}  // namespace wheeltwin::scenario
