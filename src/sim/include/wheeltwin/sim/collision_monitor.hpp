// Collisions of the chair with the road's obstacles and ramps: every physics step the monitor
// reads MuJoCo's contacts and keeps one event per touching pair (a chair geom, an obstacle or
// ramp geom, or the floor) with its peak normal force. Rolling is not a collision: a wheel,
// caster or anti-tip roller sphere on the floor, or on a ramp or obstacle surface within
// kRollingNormalMax_rad of vertical (driving up a ramp, over a low threshold). Everything
// else is: a wheel against a kerb's or post's side, a ramp's side, and any other chair geom
// (frame, footplates, batteries, occupant) against an obstacle or ramp.
#pragma once

#include <mujoco/mujoco.h>

#include <cstddef>
#include <string>
#include <vector>

#include "wheeltwin/model/chair_model.hpp"

namespace wheeltwin::sim {

/// A contact normal further than this from vertical is a side hit, not rolling [rad].
inline constexpr double kRollingNormalMax_rad = 45.0 * 3.14159265358979323846 / 180.0;
/// Contacts pushing less than this are grazing, not collisions [N].
inline constexpr double kCollisionMinForce_N = 1.0;
/// Touches of the same pair closer in time than this are one collision [s].
inline constexpr double kCollisionMergeGap_s = 0.1;

/// One collision: a chair geom against a geom of the world.
struct CollisionEvent {
  double start_s = 0.0;       ///< First step in contact [s].
  double end_s = 0.0;         ///< Last step in contact [s].
  int chair_geom = -1;        ///< The chair's geom.
  int other_geom = -1;        ///< The obstacle, ramp or floor geom.
  double peak_force_N = 0.0;  ///< Largest normal contact force [N].
  double peak_t_s = 0.0;      ///< When it peaked [s].
};

/// Collision events of one run, in the order they began. observe() never allocates: events
/// beyond the capacity are counted, not kept.
class CollisionMonitor {
 public:
  /// The chair's geoms are those of the model's chair (ids.chassis_body's tree). Set-up only.
  CollisionMonitor(const mjModel* m, const model::ChairIds& ids, std::size_t capacity = 64);

  /// After the physics step from t_s [s]: its contacts (those of the state at t_s).
  void observe(const mjModel* m, const mjData* d, double t_s) noexcept;

  const std::vector<CollisionEvent>& events() const noexcept { return events_; }
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  std::vector<char> chair_geom_;    // 1 for geoms of the chair
  std::vector<char> rolling_geom_;  // 1 for its wheel, caster and anti-tip roller spheres
  int floor_geom_ = -1;
  std::vector<CollisionEvent> events_;
  std::size_t dropped_ = 0;
};

/// "chair_geom (chair body) against other_geom", with MuJoCo's names (geom ids if unnamed).
std::string collision_bodies(const mjModel* m, const CollisionEvent& e);

}  // namespace wheeltwin::sim
