#include "scene_decor.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::render {

namespace {

constexpr double kPatchHalfThickness_m = 0.0015;  // patches sit just above the floor
constexpr double kPatchLayer_m = 0.0006;          // each patch this much above the one before
constexpr double kPatchRow_m = 0.02;              // staircase row height for general polygons
constexpr int kMaxPatchRows = 200;
constexpr double kOutlineHeight_m = 0.02;
constexpr double kRampSlabHalf_m = 0.05;  // half-thickness of a ramp's slope slab
constexpr Rgba kRampColour = {0.62f, 0.58f, 0.50f, 1.0f};
constexpr Rgba kObstacleColour = {0.40f, 0.36f, 0.33f, 1.0f};
constexpr Rgba kPendingColour = {0.15f, 0.15f, 0.15f, 1.0f};  // an obstacle still to appear

// a box with centre (cx, cy, cz), half sizes (hx, hy, hz), yaw about z then pitch about the
// box's y axis
mjvGeom box(double cx, double cy, double cz, double hx, double hy, double hz, double yaw,
            double pitch, const Rgba& rgba, const FloorLight& light) {
  mjvGeom g;
  const mjtNum size[3] = {hx, hy, hz};
  const mjtNum pos[3] = {cx, cy, cz};
  const double c = std::cos(yaw), s = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  // R = Rz(yaw) * Ry(pitch)
  const mjtNum mat[9] = {c * cp, -s, c * sp, s * cp, c, s * sp, -sp, 0, cp};
  mjv_initGeom(&g, mjGEOM_BOX, size, pos, mat, rgba.data());
  g.category = mjCAT_DECOR;
  decor_material(rgba, light, g);
  return g;
}

// a flat patch box at layer height z0
mjvGeom flat_box(double cx, double cy, double hx, double hy, double yaw, double z0,
                 const Rgba& rgba, const FloorLight& light) {
  return box(cx, cy, z0 + kPatchHalfThickness_m, hx, hy, kPatchHalfThickness_m, yaw, 0.0, rgba,
             light);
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
void staircase(const std::vector<double>& xy, double z0, const Rgba& rgba, const FloorLight& light,
               std::vector<mjvGeom>& out) {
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
                             0.5 * h * 1.02, 0.0, z0, rgba, light));
    }
  }
}

// the outline of a polygon at height z, as line segments (every other one when dashed)
void outline(const std::vector<double>& xy, double z, const Rgba& rgba, bool dashed,
             std::vector<mjvGeom>& out) {
  const std::size_t n = xy.size() / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * j], by = xy[2 * j + 1];
    // dashes of about 10 cm
    const int pieces =
        dashed ? std::max(1, static_cast<int>(std::hypot(bx - ax, by - ay) / 0.1)) : 1;
    for (int k = 0; k < pieces; k += dashed ? 2 : 1) {
      const double f0 = static_cast<double>(k) / pieces, f1 = static_cast<double>(k + 1) / pieces;
      mjvGeom g;
      mjv_initGeom(&g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba.data());
      mjv_makeConnector(&g, mjGEOM_LINE, 4.0, ax + f0 * (bx - ax), ay + f0 * (by - ay), z,
                        ax + f1 * (bx - ax), ay + f1 * (by - ay), z);
      g.category = mjCAT_DECOR;
      g.emission = 1.0f;
      out.push_back(g);
    }
  }
}

// a ramp as drawn by the simulation's world: a slab whose top face rises from the floor at
// the foot, and the flat top as a box from the floor to the slope's top edge
void ramp_solid(const Outline& r, const FloorLight& light, std::vector<mjvGeom>& out) {
  const double c = std::cos(r.heading_rad), s = std::sin(r.heading_rad);
  const double ca = std::cos(r.angle_rad), sa = std::sin(r.angle_rad);
  const double t = kRampSlabHalf_m;
  const double along = 0.5 * r.length_m * ca + t * sa, up = 0.5 * r.length_m * sa - t * ca;
  out.push_back(box(r.x_m + c * along, r.y_m + s * along, up, 0.5 * r.length_m, 0.5 * r.width_m, t,
                    r.heading_rad, -r.angle_rad, kRampColour, light));
  if (r.top_length_m > 0.0) {
    const double h = r.length_m * sa, run = r.length_m * ca + 0.5 * r.top_length_m;
    out.push_back(box(r.x_m + c * run, r.y_m + s * run, 0.5 * h, 0.5 * r.top_length_m,
                      0.5 * r.width_m, 0.5 * h, r.heading_rad, 0.0, kRampColour, light));
  }
}

}  // namespace

Rgba theta_colour(double theta) {
  // stops at log2(theta) = 0, 1, 2, 3 (theta 1, 2, 4, 8)
  constexpr std::array<Rgba, 4> stops = {{{0.93f, 0.89f, 0.80f, 1.0f},
                                          {0.62f, 0.79f, 0.88f, 1.0f},
                                          {0.26f, 0.57f, 0.78f, 1.0f},
                                          {0.03f, 0.19f, 0.42f, 1.0f}}};
  const double x = std::clamp(std::log2(std::max(theta, 1.0)), 0.0, 3.0);
  const int i = std::min(static_cast<int>(x), 2);
  const float f = static_cast<float>(x - i);
  const Rgba& a = stops[i];
  const Rgba& b = stops[i + 1];
  return Rgba{a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), 1.0f};
}

std::vector<double> road_theta_values(double base_theta, const std::vector<RoadPatch>& patches) {
  std::vector<double> v = {base_theta};
  for (const auto& p : patches) v.push_back(p.theta);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

FloorLight floor_light(const mjModel* m) {
  // ambient plus diffuse times the cosine of each light on an upward face; the headlight
  // looks straight down in the top view
  std::array<double, 3> sum{0, 0, 0};
  if (m->vis.headlight.active) {
    for (int c = 0; c < 3; ++c) sum[c] += m->vis.headlight.ambient[c] + m->vis.headlight.diffuse[c];
  }
  for (int i = 0; i < m->nlight; ++i) {
    if (!m->light_active[i]) continue;
    const double down = std::max(0.0, -static_cast<double>(m->light_dir[3 * i + 2]));
    for (int c = 0; c < 3; ++c)
      sum[c] += m->light_ambient[3 * i + c] + m->light_diffuse[3 * i + c] * down;
  }
  FloorLight l;
  for (int c = 0; c < 3; ++c) l.gain[c] = static_cast<float>(std::max(sum[c], 0.05));
  return l;
}

void decor_material(const Rgba& rgba, const FloorLight& light, mjvGeom& g) {
  float mean = 0.0f;
  for (float v : light.gain) mean += v / 3.0f;
  for (int c = 0; c < 3; ++c) g.rgba[c] = std::min(1.0f, rgba[c] / std::max(light.gain[c], 1.0f));
  g.rgba[3] = rgba[3];
  g.emission = mean < 1.0f ? 1.0f - mean : 0.0f;
  g.specular = 0.0f;
  g.shininess = 0.0f;
  g.reflectance = 0.0f;
  g.texid = -1;
}

void build_road_geoms(const std::vector<RoadPatch>& patches, const std::vector<Outline>& ramps,
                      const std::vector<Outline>& obstacles, const FloorLight& light,
                      RoadGeoms& road) {
  std::vector<mjvGeom>& out = road.geoms;
  out.clear();
  road.shown_from_s.clear();
  road.shown_until_s.clear();
  constexpr double kAlways = 1e300;
  const auto shown = [&](double from, double until) {
    road.shown_from_s.resize(out.size(), from);
    road.shown_until_s.resize(out.size(), until);
  };
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const RoadPatch& p = patches[i];
    const Rgba rgba = theta_colour(p.theta);
    const double z0 = static_cast<double>(i) * kPatchLayer_m;
    if (is_rectangle(p.xy_m)) {
      const auto& v = p.xy_m;
      const double ax = v[2] - v[0], ay = v[3] - v[1];
      const double bx = v[6] - v[0], by = v[7] - v[1];
      out.push_back(flat_box(0.25 * (v[0] + v[2] + v[4] + v[6]), 0.25 * (v[1] + v[3] + v[5] + v[7]),
                             0.5 * std::hypot(ax, ay), 0.5 * std::hypot(bx, by), std::atan2(ay, ax),
                             z0, rgba, light));
    } else {
      staircase(p.xy_m, z0, rgba, light, out);
    }
  }
  shown(-kAlways, kAlways);

  // ramps: solid slabs (outlines when road.json lacks their sizes)
  for (const auto& r : ramps) {
    if (r.length_m > 0.0 && r.width_m > 0.0) {
      ramp_solid(r, light, out);
    } else {
      outline(r.xy_m, kOutlineHeight_m, kRampColour, false, out);
    }
    shown(-kAlways, kAlways);
  }
  // obstacles: solid boxes over their footprint; one still to appear as a dashed outline
  for (const auto& o : obstacles) {
    if (o.appear_s > 0.0) {
      outline(o.xy_m, kOutlineHeight_m, kPendingColour, true, out);
      shown(-kAlways, o.appear_s);
    }
    if (o.height_m > 0.0 && is_rectangle(o.xy_m)) {
      const auto& v = o.xy_m;
      const double ax = v[2] - v[0], ay = v[3] - v[1];
      const double bx = v[6] - v[0], by = v[7] - v[1];
      out.push_back(box(0.25 * (v[0] + v[2] + v[4] + v[6]), 0.25 * (v[1] + v[3] + v[5] + v[7]),
                        0.5 * o.height_m, 0.5 * std::hypot(ax, ay), 0.5 * std::hypot(bx, by),
                        0.5 * o.height_m, std::atan2(ay, ax), 0.0, kObstacleColour, light));
    } else {
      outline(o.xy_m, kOutlineHeight_m, kObstacleColour, false, out);
    }
    shown(o.appear_s, kAlways);
  }
}

void append_road(const RoadGeoms& road, double t_s, mjvScene& scn) {
  for (std::size_t i = 0; i < road.geoms.size() && scn.ngeom < scn.maxgeom; ++i) {
    if (road.shown_from_s[i] <= t_s && t_s < road.shown_until_s[i])
      scn.geoms[scn.ngeom++] = road.geoms[i];
  }
}

void colour_floor(const mjModel* m, double theta, const FloorLight& light, int first,
                  mjvScene& scn) {
  for (int i = first; i < scn.ngeom; ++i) {
    mjvGeom& g = scn.geoms[i];
    if (g.objtype != mjOBJ_GEOM || g.objid < 0 || g.type != mjGEOM_PLANE) continue;
    if (m->geom_bodyid[g.objid] != 0) continue;
    decor_material(theta_colour(theta), light, g);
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

void lift_geoms(int first, double dz_m, mjvScene& scn) {
  for (int i = first; i < scn.ngeom; ++i) scn.geoms[i].pos[2] += static_cast<float>(dz_m);
}

}  // namespace wheeltwin::render
