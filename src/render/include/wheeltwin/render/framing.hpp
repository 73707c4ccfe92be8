// Screen areas of a tile (scene, HUD strip, inset strip) and the top camera fitted to the
// scene area, so that the path, the chairs and the overlays never cover one another.
#pragma once

#include <mujoco/mujoco.h>

#include <span>

namespace wheeltwin::render {

/// A rectangle of the frame in pixels, origin bottom left (OpenGL order).
struct PixelRect {
  int left = 0, bottom = 0, width = 0, height = 0;
  bool contains(double u, double v) const {
    return u >= left && u <= left + width && v >= bottom && v <= bottom + height;
  }
};

/// The screen areas of one tile: the 3-D scene (`scene`) and, when the HUD is on, the strip
/// above it (`hud`: the title and the HUD text) and the strip below it (`insets`: the legend
/// and the error plots). Without the HUD the scene fills the tile.
struct TileLayout {
  PixelRect tile, scene, hud, insets;
};

/// Splits `tile` into its areas: `hud_height_px` for the strip above the scene, about a
/// quarter of the height (at least 110 px; none in tiles lower than 400 px) for the strip
/// below, the rest for the scene.
TileLayout layout_tile(const PixelRect& tile, bool hud, int hud_height_px);

/// The top-down camera of a tile, for projecting world points into the image: a pinhole at
/// height distance_m above (lookat_x_m, lookat_y_m, 0) looking down, +x to the right and +y up
/// in the image, vertical field of view fovy_deg, drawn into the pixel rectangle `viewport`.
struct TopView {
  double lookat_x_m = 0.0;
  double lookat_y_m = 0.0;
  double distance_m = 1.0;
  double fovy_deg = 45.0;
  PixelRect viewport;
  /// The floor region the view was fitted to [m] and the height of its highest point [m].
  double x_min_m = 0.0, x_max_m = 0.0, y_min_m = 0.0, y_max_m = 0.0, top_m = 0.0;
};

/// Projects the world point (x, y, z) [m] through a top view to frame pixels (u right, v up,
/// pixel centres at +0.5); false for points at or above the camera.
bool project_top(const TopView& view, double x_m, double y_m, double z_m, double& u_px,
                 double& v_px);

/// Extent of a chair about its axle point P: the radius [m] of the smallest upright cylinder
/// about P that holds every geom of the chair at any heading, and its top height [m].
struct ChairExtent {
  double radius_m = 0.8;
  double top_m = 1.4;
};

/// The extent of the bodies under `root_body` (the chassis) of `m` at qpos0, from MuJoCo's
/// geom bounding boxes; the default extent when root_body < 0.
ChairExtent chair_extent(const mjModel* m, int root_body);

/// The top view over `viewport` that shows every point of `path_xy_m` (x0, y0, x1, y1, ...
/// of the chairs' axle points P, or of points within `reach_m` of them) with a chair of
/// `chair` standing there at any heading, and every point of `extra_xy_m` (ramps, obstacles)
/// at floor level, inside the viewport less `margin_px` on each side.
TopView fit_top_view(std::span<const double> path_xy_m, double reach_m, const ChairExtent& chair,
                     std::span<const double> extra_xy_m, double extra_top_m,
                     const PixelRect& viewport, double fovy_deg, int margin_px);

}  // namespace wheeltwin::render
