#include "scenario/road_loader.hpp"

namespace wheeltwin::scenario {

RoadSpec read_road(MapReader& scenario_root) {
  RoadSpec road;
  MapReader r(scenario_root.node("road"), "road", scenario_root.log());
  road.contact = r.string("contact", road.contact, {"mujoco"});
  road.friction = r.number("friction", road.friction, in_range(0.0, 10.0));
  r.done();
  return road;
}

}  // namespace wheeltwin::scenario
