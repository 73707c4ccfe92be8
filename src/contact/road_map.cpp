#include "wheeltwin/contact/road_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "wheeltwin/input/json_text.hpp"

namespace wheeltwin::contact {
namespace {

using input::json_number;
using input::json_quoted;

// smoothstep on [0, 1]
double smoothstep(double t) noexcept {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// the world quaternion text of a yaw then a pitch about the new y axis
std::string quat_text(double yaw_rad, double pitch_rad) {
  const double cy = std::cos(0.5 * yaw_rad), sy = std::sin(0.5 * yaw_rad);
  const double cp = std::cos(0.5 * pitch_rad), sp = std::sin(0.5 * pitch_rad);
  // q = q_yaw * q_pitch
  return num(cy * cp) + " " + num(-sy * sp) + " " + num(cy * sp) + " " + num(sy * cp);
}

// the floor's contact classes, plus the chair body geoms' bit (model::kObstacleContactBit = 4)
const char* kGroundAttrs = R"( contype="1" conaffinity="6" condim="3" friction="1 0.005 0.0001")";

}  // namespace

double signed_distance(const scenario::RoadPatch& patch, double x_m, double y_m) noexcept {
  const auto& v = patch.vertices_m;
  const std::size_t n = v.size();
  if (n < 3) return -std::numeric_limits<double>::infinity();
  bool inside = false;
  double d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = v[i][0], yi = v[i][1], xj = v[j][0], yj = v[j][1];
    // crossing test for the inside, closest point on the edge for the distance
    if ((yi > y_m) != (yj > y_m) && x_m < (xj - xi) * (y_m - yi) / (yj - yi) + xi) inside = !inside;
    const double ex = xj - xi, ey = yj - yi;
    const double len2 = ex * ex + ey * ey;
    const double t =
        len2 > 0.0 ? std::clamp(((x_m - xi) * ex + (y_m - yi) * ey) / len2, 0.0, 1.0) : 0.0;
    const double dx = x_m - (xi + t * ex), dy = y_m - (yi + t * ey);
    d2 = std::min(d2, dx * dx + dy * dy);
  }
  const double d = std::sqrt(d2);
  return inside ? d : -d;
}

RoadMap::RoadMap(double theta) {
  road_.theta = theta;
}

RoadMap::RoadMap(const scenario::RoadSpec& road) : road_(road) {}

double RoadMap::theta_at(double x_m, double y_m) const noexcept {
  double theta = road_.theta;
  for (const scenario::RoadPatch& p : road_.patches) {
    const double sd = signed_distance(p, x_m, y_m);
    const double w = std::max(p.transition_m, 0.0);
    const double k = w > 0.0 ? smoothstep(0.5 + sd / w) : (sd >= 0.0 ? 1.0 : 0.0);
    theta += (p.theta - theta) * k;
  }
  return theta;
}

std::string road_world_xml(const scenario::RoadSpec& road) {
  std::ostringstream x;
  int k = 0;
  for (const scenario::RampSpec& r : road.ramps) {
    // the slope: a slab whose top face rises from the floor at the foot, its bulk below
    const double t = 0.05;  // slab half-thickness [m]
    const double c = std::cos(r.heading_rad), s = std::sin(r.heading_rad);
    const double ca = std::cos(r.angle_rad), sa = std::sin(r.angle_rad);
    const double along = 0.5 * r.length_m * ca + t * sa, up = 0.5 * r.length_m * sa - t * ca;
    x << "<geom name=\"ramp_" << k << "\" type=\"box\" size=\"" << num(0.5 * r.length_m) << " "
      << num(0.5 * r.width_m) << " " << num(t) << "\" pos=\"" << num(r.x_m + c * along) << " "
      << num(r.y_m + s * along) << " " << num(up) << "\" quat=\""
      << quat_text(r.heading_rad, -r.angle_rad) << "\"" << kGroundAttrs
      << " rgba=\"0.55 0.5 0.42 1\"/>\n";
    if (r.top_length_m > 0.0) {
      // the flat top: a box from the floor up to the slope's top edge
      const double h = r.length_m * sa, run = r.length_m * ca + 0.5 * r.top_length_m;
      x << "<geom name=\"ramp_" << k << "_top\" type=\"box\" size=\"" << num(0.5 * r.top_length_m)
        << " " << num(0.5 * r.width_m) << " " << num(0.5 * h) << "\" pos=\"" << num(r.x_m + c * run)
        << " " << num(r.y_m + s * run) << " " << num(0.5 * h) << "\" quat=\""
        << quat_text(r.heading_rad, 0.0) << "\"" << kGroundAttrs << " rgba=\"0.55 0.5 0.42 1\"/>\n";
    }
    ++k;
  }
  k = 0;
  for (const scenario::ObstacleSpec& o : road.obstacles) {
    const std::string pose = "pos=\"" + num(o.x_m) + " " + num(o.y_m) + " " +
                             num(0.5 * o.height_m) + "\" quat=\"" + quat_text(o.heading_rad, 0.0) +
                             "\"";
    // an appearing obstacle: a mocap body that the simulation moves into place at appear_s
    if (o.appear_s > 0.0)
      x << "<body name=\"obstacle_" << k << "\" mocap=\"true\" " << pose << " user=\""
        << num(o.appear_s) << "\">\n";
    x << "<geom name=\"obstacle_" << k++ << "\" type=\"box\" size=\"" << num(0.5 * o.size_x_m)
      << " " << num(0.5 * o.size_y_m) << " " << num(0.5 * o.height_m) << "\" "
      << (o.appear_s > 0.0 ? std::string() : pose) << kGroundAttrs << " rgba=\"0.7 0.3 0.2 1\"/>\n";
    if (o.appear_s > 0.0) x << "</body>\n";
  }
  return x.str();
}

namespace {

// a rectangle's corners in the floor plane as JSON [[x, y], ...]: from (x, y) along heading
// from `from_m` to `to_m`, half_width_m to either side
std::string rectangle_json(double x_m, double y_m, double heading_rad, double from_m, double to_m,
                           double half_width_m) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  std::string out = "[";
  const double along[4] = {from_m, to_m, to_m, from_m};
  const double across[4] = {-half_width_m, -half_width_m, half_width_m, half_width_m};
  for (int k = 0; k < 4; ++k) {
    out += (k ? ", [" : "[") + json_number(x_m + c * along[k] - s * across[k]) + ", " +
           json_number(y_m + s * along[k] + c * across[k]) + "]";
  }
  return out + "]";
}

}  // namespace

std::string road_json(const scenario::RoadSpec& road) {
  std::ostringstream j;
  j << "{\n  \"contact\": " << json_quoted(input::to_string(road.contact))
    << ",\n  \"tyre\": " << json_quoted(road.tyre.name)
    << ",\n  \"theta\": " << json_number(road.theta)
    << ",\n  \"transition_m\": " << json_number(road.transition_m)
    << ",\n  \"slope_rad\": " << json_number(road.slope_rad)
    << ",\n  \"slope_heading_rad\": " << json_number(road.slope_heading_rad)
    << ",\n  \"patches\": [";
  for (std::size_t i = 0; i < road.patches.size(); ++i) {
    const scenario::RoadPatch& p = road.patches[i];
    j << (i ? "," : "") << "\n    {\"name\": " << json_quoted(p.name)
      << ", \"theta\": " << json_number(p.theta)
      << ", \"transition_m\": " << json_number(p.transition_m) << ", \"vertices_m\": [";
    for (std::size_t v = 0; v < p.vertices_m.size(); ++v)
      j << (v ? ", " : "") << "[" << json_number(p.vertices_m[v][0]) << ", "
        << json_number(p.vertices_m[v][1]) << "]";
    j << "]}";
  }
  j << "\n  ],\n  \"ramps\": [";
  for (std::size_t i = 0; i < road.ramps.size(); ++i) {
    const scenario::RampSpec& r = road.ramps[i];
    j << (i ? "," : "") << "\n    {\"x_m\": " << json_number(r.x_m)
      << ", \"y_m\": " << json_number(r.y_m) << ", \"heading_rad\": " << json_number(r.heading_rad)
      << ", \"angle_rad\": " << json_number(r.angle_rad)
      << ", \"length_m\": " << json_number(r.length_m)
      << ", \"width_m\": " << json_number(r.width_m)
      << ", \"top_length_m\": " << json_number(r.top_length_m) << ", \"footprint_m\": "
      << rectangle_json(r.x_m, r.y_m, r.heading_rad, 0.0,
                        r.length_m * std::cos(r.angle_rad) + r.top_length_m, 0.5 * r.width_m)
      << "}";
  }
  j << "\n  ],\n  \"obstacles\": [";
  for (std::size_t i = 0; i < road.obstacles.size(); ++i) {
    const scenario::ObstacleSpec& o = road.obstacles[i];
    j << (i ? "," : "") << "\n    {\"x_m\": " << json_number(o.x_m)
      << ", \"y_m\": " << json_number(o.y_m) << ", \"heading_rad\": " << json_number(o.heading_rad)
      << ", \"size_x_m\": " << json_number(o.size_x_m)
      << ", \"size_y_m\": " << json_number(o.size_y_m)
      << ", \"height_m\": " << json_number(o.height_m)
      << ", \"appear_s\": " << json_number(o.appear_s) << ", \"footprint_m\": "
      << rectangle_json(o.x_m, o.y_m, o.heading_rad, -0.5 * o.size_x_m, 0.5 * o.size_x_m,
                        0.5 * o.size_y_m)
      << "}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

}  // namespace wheeltwin::contact
