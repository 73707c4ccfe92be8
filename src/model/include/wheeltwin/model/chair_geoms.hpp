// Which geoms belong to the chair, and the contact classes its body geoms get at load.
#pragma once

#include <mujoco/mujoco.h>

#include "wheeltwin/model/chair_model.hpp"

namespace wheeltwin::model {

/// Bit of contype (chair body geoms) and conaffinity (obstacles and ramps) for collisions.
inline constexpr int kObstacleContactBit = 4;

/// True when the geom hangs from the chair's root body (the chassis and everything on it).
bool in_chair(const mjModel* m, int geom, const ChairIds& ids) noexcept;

/// Lets the chair's body geoms (frame, seat, batteries, footplates, occupant; not the wheel
/// spheres and the visual meshes and tyres) touch the road's obstacles and ramps, which
/// carry kObstacleContactBit in their conaffinity. Nothing else changes: the floor and the
/// wheels do not carry the bit. Used once at load.
void enable_obstacle_contacts(mjModel* m, const ChairIds& ids) noexcept;

}  // namespace wheeltwin::model
