#include "wheeltwin/render/framing.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinClearance_m = 0.5;  // the camera stays this far above the highest point
constexpr int kHudPad_px = 6;            // padding above and below the HUD text
constexpr double kInsetShare = 0.27;     // share of the tile height given to the inset strip
constexpr int kMinInset_px = 110;
constexpr int kMinScene_px = 80;
constexpr int kMinInsetTile_px = 400;  // tiles lower than this get no inset strip
}  // namespace

TileLayout layout_tile(const PixelRect& tile, bool hud, int hud_height_px) {
  TileLayout l;
  l.tile = tile;
  l.scene = tile;
  if (!hud) return l;
  // strips: the hud text on top, the legend and the plots below, the scene between them
  const int top_px = hud_height_px + 2 * kHudPad_px;
  int inset_px = std::max(kMinInset_px, static_cast<int>(std::lround(kInsetShare * tile.height)));
  if (tile.height < kMinInsetTile_px) inset_px = 0;
  inset_px = std::min(inset_px, std::max(0, tile.height - top_px - kMinScene_px));
  const int scene_px = std::max(0, tile.height - top_px - inset_px);
  l.insets = PixelRect{tile.left, tile.bottom, tile.width, inset_px};
  l.scene = PixelRect{tile.left, tile.bottom + inset_px, tile.width, scene_px};
  l.hud = PixelRect{tile.left, tile.bottom + inset_px + scene_px, tile.width,
                    tile.height - inset_px - scene_px};
  return l;
}

bool project_top(const TopView& view, double x_m, double y_m, double z_m, double& u_px,
                 double& v_px) {
  const double depth = view.distance_m - z_m;
  if (!(depth > 0.0)) return false;
  const double tan_half = std::tan(0.5 * view.fovy_deg * kPi / 180.0);
  const double f = 0.5 * view.viewport.height / (depth * tan_half);  // pixels per metre
  u_px = view.viewport.left + 0.5 * view.viewport.width + (x_m - view.lookat_x_m) * f;
  v_px = view.viewport.bottom + 0.5 * view.viewport.height + (y_m - view.lookat_y_m) * f;
  return true;
}

ChairExtent chair_extent(const mjModel* m, int root_body) {
  ChairExtent e;
  if (m == nullptr || root_body < 0) return e;
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const double px = d->xpos[3 * root_body], py = d->xpos[3 * root_body + 1];
  double radius = 0.0, top = 0.0;
  const auto add = [&](const double* p) {
    radius = std::max(radius, std::hypot(p[0] - px, p[1] - py));
    top = std::max(top, p[2]);
  };
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b != root_body && m->body_rootid[b] != root_body) continue;
    const double* c = d->geom_xpos + 3 * g;
    if (m->geom_type[g] == mjGEOM_BOX) {
      // the eight corners of a box, exactly
      const double* s = m->geom_size + 3 * g;
      const double* r = d->geom_xmat + 9 * g;
      for (int k = 0; k < 8; ++k) {
        const double l[3] = {(k & 1 ? 1 : -1) * s[0], (k & 2 ? 1 : -1) * s[1],
                             (k & 4 ? 1 : -1) * s[2]};
        double p[3];
        for (int i = 0; i < 3; ++i)
          p[i] = c[i] + r[3 * i] * l[0] + r[3 * i + 1] * l[1] + r[3 * i + 2] * l[2];
        add(p);
      }
    } else {
      // any other shape: its bounding sphere
      const double rb = m->geom_rbound[g];
      radius = std::max(radius, std::hypot(c[0] - px, c[1] - py) + rb);
      top = std::max(top, c[2] + rb);
    }
  }
  mj_deleteData(d);
  if (radius > 0.0) e.radius_m = radius;
  if (top > 0.0) e.top_m = top;
  return e;
}

TopView fit_top_view(std::span<const double> path_xy_m, double reach_m, const ChairExtent& chair,
                     std::span<const double> extra_xy_m, double extra_top_m,
                     const PixelRect& viewport, double fovy_deg, int margin_px) {
  // floor region: the chairs' cylinders around the path, the extra points
  const double r = chair.radius_m + reach_m;
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  const auto grow = [&](double x, double y, double pad) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x_min = std::min(x_min, x - pad);
    x_max = std::max(x_max, x + pad);
    y_min = std::min(y_min, y - pad);
    y_max = std::max(y_max, y + pad);
  };
  for (std::size_t i = 0; i + 1 < path_xy_m.size(); i += 2) grow(path_xy_m[i], path_xy_m[i + 1], r);
  for (std::size_t i = 0; i + 1 < extra_xy_m.size(); i += 2)
    grow(extra_xy_m[i], extra_xy_m[i + 1], 0.0);
  if (x_min > x_max) grow(0.0, 0.0, r);

  TopView v;
  v.viewport = viewport;
  v.fovy_deg = fovy_deg;
  v.x_min_m = x_min;
  v.x_max_m = x_max;
  v.y_min_m = y_min;
  v.y_max_m = y_max;
  v.top_m = std::max(chair.top_m, extra_top_m);
  v.lookat_x_m = 0.5 * (x_min + x_max);
  v.lookat_y_m = 0.5 * (y_min + y_max);
  // height: each point at most the free half-width or half-height away from the centre
  const double tan_half = std::tan(0.5 * fovy_deg * kPi / 180.0);
  const double half_h = 0.5 * viewport.height;
  const double avail_w = std::max(1.0, 0.5 * viewport.width - margin_px);
  const double avail_h = std::max(1.0, half_h - margin_px);
  const double k = half_h / tan_half;
  const double dx = 0.5 * (x_max - x_min), dy = 0.5 * (y_max - y_min);
  // the region's corners, at the chair's top when it comes from the path (conservative)
  const double top = std::max(chair.top_m, extra_top_m);
  double h = std::max(dx * k / avail_w, dy * k / avail_h) + top;
  v.distance_m = std::max(h, top + kMinClearance_m);
  return v;
}

}  // namespace wheeltwin::render
