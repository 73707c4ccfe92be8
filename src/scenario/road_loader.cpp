#include "wheeltwin/scenario/road_loader.hpp"

#include <cmath>
#include <cstdlib>

#include "wheeltwin/input/input_file.hpp"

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
    double xy[2] = {0.0, 0.0};
    bool ok = true;
    for (int k = 0; k < 2; ++k) {
      ok = ok && v[k].IsScalar() && YAML::convert<double>::decode(v[k], xy[k]) &&
           std::abs(xy[k]) <= kMaxCoordinate_m;
    }
    if (!ok) {
      log.add(v, at, "must be [x, y]: two numbers in [-1e5, 1e5] m");
      continue;
    }
    patch.vertices_m.push_back({xy[0], xy[1]});
  }
}

RoadPatch read_patch(const YAML::Node& n, const std::string& path, IssueLog& log,
                     double road_transition_m) {
  RoadPatch p;
  MapReader r(n, path, log);
  p.name = r.string("name", path);
  p.theta = r.required_number("theta", in_range(1e-3, 100.0));
  p.transition_m = r.number("transition_m", road_transition_m, in_range(0.0, 100.0));
  const bool rect = r.has("rect"), poly = r.has("polygon");
  if (rect == poly) {
    r.missing("rect", "give exactly one of rect {x_min_m, x_max_m, y_min_m, y_max_m} or polygon");
  } else if (rect) {
    MapReader b(r.node("rect"), r.child_path("rect"), log);
    const double x0 = b.required_number("x_min_m", magnitude_at_most(kMaxCoordinate_m));
    const double x1 = b.required_number("x_max_m", greater_than(x0));
    const double y0 = b.required_number("y_min_m", magnitude_at_most(kMaxCoordinate_m));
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
  q.x_m = r.number("x_m", q.x_m, magnitude_at_most(kMaxCoordinate_m));
  q.y_m = r.number("y_m", q.y_m, magnitude_at_most(kMaxCoordinate_m));
  q.heading_rad = r.angle("heading", false).value_or(0.0);
  q.angle_rad = r.angle("angle", true).value_or(q.angle_rad);
  if (!(q.angle_rad > 0.0 && q.angle_rad < 0.5)) r.missing("angle_deg", "must be in (0, 28.6) deg");
  q.length_m = r.number("length_m", q.length_m, in_range(1e-3, 1e3));
  q.width_m = r.number("width_m", q.width_m, in_range(1e-3, 1e3));
  q.top_length_m = r.number("top_length_m", q.top_length_m, in_range(0.0, 1e3));
  r.done();
  return q;
}

ObstacleSpec read_obstacle(const YAML::Node& n, const std::string& path, IssueLog& log) {
  ObstacleSpec o;
  MapReader r(n, path, log);
  o.x_m = r.required_number("x_m", magnitude_at_most(kMaxCoordinate_m));
  o.y_m = r.required_number("y_m", magnitude_at_most(kMaxCoordinate_m));
  o.heading_rad = r.angle("heading", false).value_or(0.0);
  o.size_x_m = r.number("size_x_m", o.size_x_m, in_range(1e-3, 1e3));
  o.size_y_m = r.number("size_y_m", o.size_y_m, in_range(1e-3, 1e3));
  o.height_m = r.number("height_m", o.height_m, in_range(1e-3, 1e2));
  o.appear_s = r.number("appear_s", o.appear_s, in_range(0.0, 3600.0));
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
  const YAML::Node root = load_document_file(file);
  TyreSpec t;
  MapReader r(root, "", log);
  t.name = r.required_string("name");
  t.source = r.required_string("source");
  control::lugre::Params& p = t.lugre.longitudinal;
  {
    MapReader l(r.node("lugre"), "lugre", log);
    p.sigma0_per_m = l.required_number("sigma0_per_m", in_range(1e-3, 1e7));
    p.sigma1_s_per_m = l.required_number("sigma1_s_per_m", in_range(0.0, 1e4));
    p.sigma2_s_per_m = l.required_number("sigma2_s_per_m", in_range(0.0, 1e3));
    p.mu_c = l.required_number("mu_c", in_range(1e-3, 5.0));
    p.mu_s = l.required_number("mu_s", in_range(p.mu_c, 5.0));
    p.v_s_mps = l.required_number("v_s_mps", in_range(1e-4, 100.0));
    t.lugre.sigma0_lat_per_m = l.number("sigma0_lat_per_m", p.sigma0_per_m, in_range(1e-3, 1e7));
    t.lugre.sigma1_lat_s_per_m =
        l.number("sigma1_lat_s_per_m", p.sigma1_s_per_m, in_range(0.0, 1e4));
    t.lugre.sigma2_lat_s_per_m =
        l.number("sigma2_lat_s_per_m", p.sigma2_s_per_m, in_range(0.0, 1e3));
    t.bore_radius_m = l.number("bore_radius_m", t.bore_radius_m, in_range(0.0, 0.5));
    l.done();
  }
  if (r.has("relaxation")) {
    MapReader x(r.node("relaxation"), "relaxation", log);
    t.carcass_stiffness_N_per_m =
        x.number("carcass_stiffness_N_per_m", t.carcass_stiffness_N_per_m, in_range(1.0, 1e9));
    t.slip_stiffness_N = x.number("slip_stiffness_N", t.slip_stiffness_N, in_range(1.0, 1e8));
    t.relaxation_min_speed_mps =
        x.number("min_speed_mps", t.relaxation_min_speed_mps, in_range(1e-4, 10.0));
    x.done();
  }
  r.done();
  log.throw_if_any();
  return t;
}

RoadSpec read_road(MapReader& scenario_root) {
  RoadSpec road;
  MapReader r(scenario_root.node("road"), "road", scenario_root.log());
  road.contact = r.enumeration("contact", road.contact);
  road.friction = r.number("friction", road.friction, in_range(0.0, 10.0));
  road.theta = r.number("theta", road.theta, in_range(1e-3, 100.0));
  road.transition_m = r.number("transition_m", road.transition_m, in_range(0.0, 100.0));
  const std::string tyre = r.string("tyre", road.tyre.name);
  road.patches = read_list<RoadPatch>(
      r, "patches", [&road](const YAML::Node& n, const std::string& path, IssueLog& log) {
        return read_patch(n, path, log, road.transition_m);
      });
  if (r.has("slope")) {
    MapReader s(r.node("slope"), r.child_path("slope"), r.log());
    road.slope_rad = s.angle("angle", true).value_or(0.0);
    if (std::abs(road.slope_rad) >= 0.5) s.missing("angle_deg", "must be below 28.6 deg");
    road.slope_heading_rad = s.angle("uphill_heading", false).value_or(0.0);
    s.done();
  }
  road.ramps = read_list<RampSpec>(r, "ramps", read_ramp);
  road.obstacles = read_list<ObstacleSpec>(r, "obstacles", read_obstacle);
  const bool tyre_given = r.has("tyre");
  const YAML::Node tyre_node = r.node("tyre");
  r.done();
  if (road.contact == ContactKind::kMujoco && !tyre_given) return road;
  // the tyre file: a missing or unreadable one is an error at road.tyre, its rules in itself
  const fs::path tf = tyre_file(tyre);
  if (const std::string bad = input::regular_file_problem(tf, input::kMaxYamlBytes); !bad.empty()) {
    r.log().add_at(tyre_given ? tyre_node.Mark() : r.self().Mark(), "road.tyre", tyre,
                   bad + " (" + tf.string() + ")");
    return road;
  }
  road.tyre = load_tyre(tf);
  return road;
}

}  // namespace wheeltwin::scenario
