// A realistic rear-wheel-drive power wheelchair with occupant, for the reduced-plant tests
// and studies (the dissertation gives no numbers). The twin's own model file is separate.
#pragma once

#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control::models {

/// Parameters of a mid-size power chair (about 85 kg, e.g. Permobil M3-class) carrying a
/// 75 kg occupant: 0.34 m (13.5 in) drive wheels on a 0.56 m track, the centre of mass
/// 0.15 m ahead of the drive axle. I is a 0.9 m x 0.6 m uniform box of the body mass plus the
/// wheel terms of the dissertation's definition; I_w includes the motor armature reflected
/// through an 18:1 gearbox (about 2e-4 kg m^2 x 18^2) plus the wheel itself. The whole
/// chair's centre of mass stands 0.45 m above the floor (seat 0.5 m, occupant's torso above
/// it, batteries below) and the casters touch the floor 0.45 m ahead of the drive axle.
inline PlatformParams example_platform() {
  PlatformParams p;
  p.m_kg = 160.0;
  p.m_w_kg = 3.0;
  p.I_kgm2 = 15.6;
  p.I_w_kgm2 = 0.10;
  p.R_m = 0.28;
  p.r_m = 0.17;
  p.d_m = 0.15;
  p.h_cg_m = 0.45;
  p.wheelbase_m = 0.45;
  return p;
}

/// The tyre used with example_platform(): the default LuGre parameters.
inline lugre::Params example_tyre() {
  return lugre::Params{};
}

}  // namespace wheeltwin::control::models
