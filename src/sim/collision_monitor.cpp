#include "wheeltwin/sim/collision_monitor.hpp"

#include <cmath>
#include <string_view>

#include "wheeltwin/model/chair_geoms.hpp"

namespace wheeltwin::sim {
namespace {

std::string geom_label(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n != nullptr && *n != '\0' ? std::string(n) : "geom " + std::to_string(g);
}

}  // namespace

CollisionMonitor::CollisionMonitor(const mjModel* m, const model::ChairIds& ids,
                                   std::size_t capacity)
    : chair_geom_(m->ngeom, 0), rolling_geom_(m->ngeom, 0), floor_geom_(ids.floor_geom) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (!model::in_chair(m, g, ids)) continue;
    chair_geom_[g] = 1;
    // the rolling spheres: the geoms that collide with the floor
    rolling_geom_[g] = (m->geom_contype[g] & m->geom_conaffinity[ids.floor_geom]) != 0 ||
                       (m->geom_conaffinity[g] & m->geom_contype[ids.floor_geom]) != 0;
  }
  events_.reserve(capacity);
}

void CollisionMonitor::observe(const mjModel* m, const mjData* d, double t_s) noexcept {
  const double cos_max = std::cos(kRollingNormalMax_rad);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool c1 = chair_geom_[c.geom1] != 0, c2 = chair_geom_[c.geom2] != 0;
    if (c1 == c2 || c.efc_address < 0) continue;
    const int mine = c1 ? c.geom1 : c.geom2, other = c1 ? c.geom2 : c.geom1;
    // rolling: a wheel sphere on the floor, or on a surface within the angle of vertical
    if (rolling_geom_[mine] != 0 && (other == floor_geom_ || std::abs(c.frame[2]) >= cos_max))
      continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    if (!(f[0] >= kCollisionMinForce_N)) continue;

    // the pair's current event, or a new one
    CollisionEvent* e = nullptr;
    for (CollisionEvent& x : events_) {
      if (x.chair_geom == mine && x.other_geom == other && t_s - x.end_s <= kCollisionMergeGap_s)
        e = &x;
    }
    if (e == nullptr) {
      if (events_.size() == events_.capacity()) {
        ++dropped_;
        continue;
      }
      events_.push_back(CollisionEvent{t_s, t_s, mine, other, 0.0, t_s});
      e = &events_.back();
    }
    e->end_s = t_s;
    if (f[0] > e->peak_force_N) {
      e->peak_force_N = f[0];
      e->peak_t_s = t_s;
    }
  }
}

std::string collision_bodies(const mjModel* m, const CollisionEvent& e) {
  const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[e.chair_geom]);
  return geom_label(m, e.chair_geom) + " (" + (body != nullptr ? body : "chair") + ") against " +
         geom_label(m, e.other_geom);
}

}  // namespace wheeltwin::sim
