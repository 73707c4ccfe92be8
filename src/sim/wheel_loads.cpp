#include "wheeltwin/sim/wheel_loads.hpp"

namespace wheeltwin::sim {

WheelLoads wheel_loads(const mjModel* m, const mjData* d, const model::ChairIds& ids) noexcept {
  WheelLoads out;
  const int ground[kGroundWheels] = {ids.wheel_geom[0], ids.wheel_geom[1], ids.caster_geom[0],
                                     ids.caster_geom[1]};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.efc_address < 0) continue;  // excluded or beyond the margin: no force
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    for (int w = 0; w < kGroundWheels; ++w) {
      if (ground[w] >= 0 && (con.geom1 == ground[w] || con.geom2 == ground[w]))
        out.wheel_N[w] += f[0];
    }
    for (int a = 0; a < 2; ++a) {
      if (ids.anti_tip_geom[a] >= 0 &&
          (con.geom1 == ids.anti_tip_geom[a] || con.geom2 == ids.anti_tip_geom[a]))
        out.anti_tip_N[a] += f[0];
    }
  }
  for (int w = 0; w < kGroundWheels; ++w) {
    if (ground[w] < 0) continue;
    const int b = m->geom_bodyid[ground[w]];
    out.wheel_xy_m(0, w) = d->xpos[3 * b];
    out.wheel_xy_m(1, w) = d->xpos[3 * b + 1];
  }
  return out;
}

}  // namespace wheeltwin::sim
