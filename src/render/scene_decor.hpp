// Decorations added to a MuJoCo scene: road patches coloured by theta, ramp outlines,
// trace lines, and tinting of a chair's geoms (ghost, run colours).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "wheeltwin/render/run_record.hpp"

namespace wheeltwin::render {

using Rgba = std::array<float, 4>;

/// Colour of a road condition: dry (theta 1), wet (theta 2), icy (theta >= 4), blended
/// linearly in between.
Rgba theta_colour(double theta);

/// The legend entries: name and theta of each anchor colour.
struct LegendEntry {
  const char* name;
  double theta;
};
inline constexpr std::array<LegendEntry, 3> kRoadLegend = {
    {{"dry (theta 1)", 1.0}, {"wet (theta 2)", 2.0}, {"icy (theta 4)", 4.0}}};

/// The road's decoration geoms and the run time from which each is shown [s].
struct RoadGeoms {
  std::vector<mjvGeom> geoms;
  std::vector<double> shown_from_s;
};

/// Flat boxes covering each road patch polygon just above the floor (a rectangle gives one
/// rotated box, any other polygon a scanline staircase of rows at most 2 cm high), orange
/// outlines of the ramps and dark red outlines of the obstacles, an appearing obstacle's from
/// its appear_s. Built once; appended every frame. (Ramps and obstacles that are geoms of the
/// model render as part of the model.)
void build_road_geoms(const std::vector<RoadPatch>& patches, const std::vector<Outline>& ramps,
                      const std::vector<Outline>& obstacles, RoadGeoms& out);

/// Appends the road geoms shown at run time t_s [s]; stops silently when the scene is full.
void append_road(const RoadGeoms& road, double t_s, mjvScene& scn);

/// Appends a line segment from a to b [m] of `width_px` pixels; false when the scene is full.
bool add_line(const double a[3], const double b[3], const Rgba& rgba, double width_px,
              mjvScene& scn);

/// Removes from geoms [first, scn.ngeom) those of model geoms on body `body`, keeping order.
void drop_body_geoms(const mjModel* m, int body, int first, mjvScene& scn);

/// Recolours geoms [first, scn.ngeom): mixes their colour towards `rgba` by `mix` in [0, 1]
/// and sets the alpha to rgba[3] (marked transparent when below 1, textures removed).
void tint_geoms(int first, const Rgba& rgba, float mix, mjvScene& scn);

}  // namespace wheeltwin::render
