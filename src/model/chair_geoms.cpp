#include "wheeltwin/model/chair_geoms.hpp"

#include <string_view>

namespace wheeltwin::model {

bool in_chair(const mjModel* m, int geom, const ChairIds& ids) noexcept {
  return m->body_rootid[m->geom_bodyid[geom]] == m->body_rootid[ids.chassis_body];
}

void enable_obstacle_contacts(mjModel* m, const ChairIds& ids) noexcept {
  for (int g = 0; g < m->ngeom; ++g) {
    if (!in_chair(m, g, ids) || m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) continue;
    if (m->geom_type[g] == mjGEOM_MESH) continue;
    // wheels, casters and rollers touch through their spheres; their visual tyres do not
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string_view name = n != nullptr ? n : "";
    if (name.ends_with("_visual") || name.find("wheel") != std::string_view::npos) continue;
    m->geom_contype[g] = kObstacleContactBit;
  }
}

}  // namespace wheeltwin::model
