#include "scene_decor.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::render {

namespace {

constexpr double kPatchHalfThickness_m = 0.0015;  // patches sit just above the floor
constexpr double kPatchRow_m = 0.02;              // staircase row height for general polygons
constexpr int kMaxPatchRows = 200;
constexpr double kRampLineHeight_m = 0.02;

// a flat box with centre (cx, cy), half sizes (hx, hy), rotated by yaw about z
mjvGeom flat_box(double cx, double cy, double hx, double hy, double yaw, const Rgba& rgba) {
  mjvGeom g;
  const mjtNum size[3] = {hx, hy, kPatchHalfThickness_m};
  const mjtNum pos[3] = {cx, cy, kPatchHalfThickness_m};
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const mjtNum mat[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  mjv_initGeom(&g, mjGEOM_BOX, size, pos, mat, rgba.data());
  g.category = mjCAT_DECOR;
  g.reflectance = 0.0f;
  return g;
}

// true when the 4-vertex polygon has right angles at all corners
bool is_rectangle(const std::vector<double>& xy) {
  if (xy.size() != 8) return false;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const int k = (i + 2) % 4;
    const double ax = xy[2 * j] - xy[2 * i], ay = xy[2 * j + 1] - xy[2 * i + 1];
    const double bx = xy[2 * k] - xy[2 * j], by = xy[2 * k + 1] - xy[2 * j + 1];
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    if (la <= 0.0 || lb <= 0.0 || std::abs(ax * bx + ay * by) > 1e-6 * la * lb) return false;
  }
  return true;
}

// scanline staircase: for each row, the polygon's intervals on the row's centre line
void staircase(const std::vector<double>& xy, const Rgba& rgba, std::vector<mjvGeom>& out) {
  const std::size_t n = xy.size() / 2;
  double y_min = xy[1], y_max = xy[1];
  for (std::size_t i = 0; i < n; ++i) {
    y_min = std::min(y_min, xy[2 * i + 1]);
    y_max = std::max(y_max, xy[2 * i + 1]);
  }
  const int rows =
      std::clamp(static_cast<int>(std::ceil((y_max - y_min) / kPatchRow_m)), 1, kMaxPatchRows);
  const double h = (y_max - y_min) / rows;
  std::vector<double> xs;
  for (int r = 0; r < rows; ++r) {
    const double yc = y_min + (r + 0.5) * h;
    xs.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const double x0 = xy[2 * i], y0 = xy[2 * i + 1];
      const double x1 = xy[2 * ((i + 1) % n)], y1 = xy[2 * ((i + 1) % n) + 1];
      if ((y0 <= yc) != (y1 <= yc)) xs.push_back(x0 + (yc - y0) / (y1 - y0) * (x1 - x0));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      out.push_back(flat_box(0.5 * (xs[k] + xs[k + 1]), yc, 0.5 * (xs[k + 1] - xs[k]),
                             0.5 * h * 1.02, 0.0, rgba));
    }
  }
}

}  // namespace

Rgba theta_colour(double theta) {
  // anchors: dry sand, wet blue, icy pale cyan
  constexpr Rgba dry = {0.80f, 0.62f, 0.36f, 1.0f};
  constexpr Rgba wet = {0.18f, 0.42f, 0.88f, 1.0f};
  constexpr Rgba icy = {0.82f, 0.96f, 1.00f, 1.0f};
  const auto blend = [](const Rgba& a, const Rgba& b, double f) {
    const float t = static_cast<float>(std::clamp(f, 0.0, 1.0));
    return Rgba{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]), 1.0f};
  };
  if (theta <= 2.0) return blend(dry, wet, theta - 1.0);
  return blend(wet, icy, (theta - 2.0) / 2.0);
}

void build_road_geoms(const std::vector<RoadPatch>& patches, const std::vector<Outline>& ramps,
                      const std::vector<Outline>& obstacles, RoadGeoms& road) {
  std::vector<mjvGeom>& out = road.geoms;
  out.clear();
  road.shown_from_s.clear();
  for (const auto& p : patches) {
    const Rgba rgba = theta_colour(p.theta);
    if (is_rectangle(p.xy_m)) {
      const auto& v = p.xy_m;
      const double ax = v[2] - v[0], ay = v[3] - v[1];
      const double bx = v[6] - v[0], by = v[7] - v[1];
      out.push_back(flat_box(0.25 * (v[0] + v[2] + v[4] + v[6]), 0.25 * (v[1] + v[3] + v[5] + v[7]),
                             0.5 * std::hypot(ax, ay), 0.5 * std::hypot(bx, by), std::atan2(ay, ax),
                             rgba));
    } else {
      staircase(p.xy_m, rgba, out);
    }
  }
  road.shown_from_s.resize(out.size(), 0.0);

  // ramp outlines orange, obstacle outlines dark red
  constexpr Rgba orange = {1.0f, 0.55f, 0.1f, 1.0f};
  constexpr Rgba dark_red = {0.55f, 0.05f, 0.05f, 1.0f};
  for (const auto* list : {&ramps, &obstacles}) {
    const Rgba& rgba = list == &ramps ? orange : dark_red;
    for (const auto& r : *list) {
      const std::size_t n = r.xy_m.size() / 2;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        mjvGeom g;
        mjv_initGeom(&g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba.data());
        mjv_makeConnector(&g, mjGEOM_LINE, 4.0, r.xy_m[2 * i], r.xy_m[2 * i + 1], kRampLineHeight_m,
                          r.xy_m[2 * j], r.xy_m[2 * j + 1], kRampLineHeight_m);
        g.category = mjCAT_DECOR;
        out.push_back(g);
      }
      road.shown_from_s.resize(out.size(), r.appear_s);
    }
  }
}

void append_road(const RoadGeoms& road, double t_s, mjvScene& scn) {
  for (std::size_t i = 0; i < road.geoms.size() && scn.ngeom < scn.maxgeom; ++i) {
    if (road.shown_from_s[i] <= t_s) scn.geoms[scn.ngeom++] = road.geoms[i];
  }
}

bool add_line(const double a[3], const double b[3], const Rgba& rgba, double width_px,
              mjvScene& scn) {
  if (scn.ngeom >= scn.maxgeom) return false;
  mjvGeom& g = scn.geoms[scn.ngeom];
  mjv_initGeom(&g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba.data());
  mjv_makeConnector(&g, mjGEOM_LINE, width_px, a[0], a[1], a[2], b[0], b[1], b[2]);
  g.category = mjCAT_DECOR;
  g.emission = 1.0f;
  ++scn.ngeom;
  return true;
}

void drop_body_geoms(const mjModel* m, int body, int first, mjvScene& scn) {
  int kept = first;
  for (int i = first; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && m->geom_bodyid[g.objid] == body) continue;
    scn.geoms[kept++] = g;
  }
  scn.ngeom = kept;
}

void tint_geoms(int first, const Rgba& rgba, float mix, mjvScene& scn) {
  for (int i = first; i < scn.ngeom; ++i) {
    mjvGeom& g = scn.geoms[i];
    for (int c = 0; c < 3; ++c) g.rgba[c] = (1.0f - mix) * g.rgba[c] + mix * rgba[c];
    g.rgba[3] = rgba[3];
    g.transparent = rgba[3] < 1.0f ? 1 : 0;
    g.texid = -1;
    g.reflectance = 0.0f;
  }
}

}  // namespace wheeltwin::render
