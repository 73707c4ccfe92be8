// The road as the contact models see it: road condition theta at a ground point, from the
// scenario's default and its patches, blended across each patch border; plus the MJCF of the
// road's ramps and obstacles and a JSON description of the road for a run's outputs.
#pragma once

#include <string>

#include "wheeltwin/scenario/road_spec.hpp"

namespace wheeltwin::contact {

/// Road condition lookup. Built once from a RoadSpec; lookups never allocate.
class RoadMap {
 public:
  /// A uniform road of condition theta [-].
  explicit RoadMap(double theta = 1.0);
  explicit RoadMap(const scenario::RoadSpec& road);

  /// Road condition at world point (x_m, y_m) [-]: the default, overlaid by each patch in
  /// order; inside a patch its theta, across a border of width w a smoothstep blend centred on
  /// the border (w = 0: a step).
  double theta_at(double x_m, double y_m) const noexcept;

 private:
  scenario::RoadSpec road_;
};

/// Signed distance from (x_m, y_m) to the border of a polygon, positive inside [m].
double signed_distance(const scenario::RoadPatch& patch, double x_m, double y_m) noexcept;

/// MJCF <geom> elements for the road's ramps and obstacles, to add to <worldbody> (through
/// model::PlantChanges::extra_world_xml). Ground geoms collide like the floor (contype 1,
/// conaffinity 2) and with the chair's body geoms (conaffinity bit model::kObstacleContactBit,
/// see sim/collision_monitor.hpp). Empty when the road has none.
std::string road_world_xml(const scenario::RoadSpec& road);

/// The road as JSON text, for a run's road.json: contact model, tyre, theta, slope, patches
/// ("vertices_m"), ramps and obstacles (their parameters and "footprint_m", the corners of
/// the area they cover on the floor; obstacles with "appear_s"). The renderer reads it.
std::string road_json(const scenario::RoadSpec& road);

}  // namespace wheeltwin::contact
