// Decorations added to a MuJoCo scene: the road coloured by theta (base road and patches),
// ramps and obstacles as solids, trace lines, and tinting of a chair's geoms (ghost, runs).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "wheeltwin/render/run_record.hpp"

namespace wheeltwin::render {

using Rgba = std::array<float, 4>;

/// The road-condition colour scale: one continuous, lightness-monotonic scale over
/// log2(theta) from theta 1 (dry, light sand) through 2 (light blue) and 4 (mid blue) to 8 and
/// above (dark navy); theta below 1 takes the colour of 1. Readable with colour-blind vision
/// (lightness alone orders it).
Rgba theta_colour(double theta);

/// The theta values a road holds: its base and every patch, sorted, duplicates removed.
std::vector<double> road_theta_values(double base_theta, const std::vector<RoadPatch>& patches);

/// Colour correction of unlit-looking decor: the light an upward-facing surface receives in
/// the model (its lights and headlight, seen from above), so that a decor geom drawn with
/// decor_material() shows the colour asked for.
struct FloorLight {
  std::array<float, 3> gain{1.0f, 1.0f, 1.0f};
};
FloorLight floor_light(const mjModel* m);

/// Sets g's colour so that it renders as `rgba` under `light`: no specular, no reflection,
/// colour divided by the light gain (or emission added where the light is below 1).
void decor_material(const Rgba& rgba, const FloorLight& light, mjvGeom& g);

/// The road's decoration geoms and the run times between which each is shown [s].
struct RoadGeoms {
  std::vector<mjvGeom> geoms;
  std::vector<double> shown_from_s;
  std::vector<double> shown_until_s;
};

/// Flat boxes covering each road patch polygon just above the floor (a rectangle gives one
/// rotated box, any other polygon a scanline staircase of rows at most 2 cm high), each patch
/// a little above the one before (no z-fighting where they overlap); ramps as solid slabs and
/// obstacles as solid boxes (from their sizes; an entry without sizes as its footprint's
/// outline); an appearing obstacle as a dashed footprint outline until appear_s and as a box
/// from then on. Built once; appended every frame.
void build_road_geoms(const std::vector<RoadPatch>& patches, const std::vector<Outline>& ramps,
                      const std::vector<Outline>& obstacles, const FloorLight& light,
                      RoadGeoms& out);

/// Appends the road geoms shown at run time t_s [s]; stops silently when the scene is full.
void append_road(const RoadGeoms& road, double t_s, mjvScene& scn);

/// Recolours the model's floor planes (geoms of the world body of type plane) in geoms
/// [first, scn.ngeom) to the colour of theta, without texture.
void colour_floor(const mjModel* m, double theta, const FloorLight& light, int first,
                  mjvScene& scn);

/// Appends a line segment from a to b [m] of `width_px` pixels; false when the scene is full.
bool add_line(const double a[3], const double b[3], const Rgba& rgba, double width_px,
              mjvScene& scn);

/// Removes from geoms [first, scn.ngeom) those of model geoms on body `body`, keeping order.
void drop_body_geoms(const mjModel* m, int body, int first, mjvScene& scn);

/// Recolours geoms [first, scn.ngeom): mixes their colour towards `rgba` by `mix` in [0, 1]
/// and sets the alpha to rgba[3] (marked transparent when below 1, textures removed).
void tint_geoms(int first, const Rgba& rgba, float mix, mjvScene& scn);

/// Raises geoms [first, scn.ngeom) by dz_m [m] (to keep coincident chairs from z-fighting).
void lift_geoms(int first, double dz_m, mjvScene& scn);

}  // namespace wheeltwin::render
