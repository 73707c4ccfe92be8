// The road: the ground under the chair, its condition, and the contact model of the drive
// wheels (see models/tyres/ for the tyre parameter sets).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "wheeltwin/control/lugre_patch.hpp"
#include "wheeltwin/input/enum_names.hpp"

namespace wheeltwin::scenario {

/// The drive wheels' contact model: `road.contact`.
enum class ContactKind {
  kMujoco,      ///< "mujoco": MuJoCo's own friction cone.
  kLugre,       ///< "lugre": the coupled LuGre patch tyre.
  kRelaxation,  ///< "relaxation": the relaxation-length tyre.
};

/// Tyre parameters of the drive wheels, loaded from a models/tyres/*.yaml file.
struct TyreSpec {
  std::string name = "wheelchair_pneumatic_indoor";  ///< Parameter set name (file stem).
  std::string source;                                ///< Where the numbers come from.
  control::lugre::PatchParams lugre{};               ///< Coupled LuGre patch parameters.
  double bore_radius_m = 0.02;  ///< Effective radius of the patch spin (bore) moment [m].
  // relaxation-length tyre (the over-actuated-vehicle thesis): u' + C_fx/(C_fk |V|) u = r_e w -
  // V_x, F_x = C_fx u
  double carcass_stiffness_N_per_m = 2.0e5;  ///< C_fx: carcass stiffness [N/m].
  double slip_stiffness_N = 8.0e3;           ///< C_fk: longitudinal slip stiffness [N].
  double relaxation_min_speed_mps = 0.05;    ///< Floor on |V| in the relaxation rate [m/s].
};

/// A region of the ground with its own road condition: a convex or concave simple polygon
/// (a rectangle is four vertices) in world x, y [m].
struct RoadPatch {
  std::string name;                               ///< For outputs.
  std::vector<std::array<double, 2>> vertices_m;  ///< Polygon corners, either orientation [m].
  double theta = 1.0;                             ///< Road condition inside [-] (> 0).
  /// Width of the blend at the border [m]; a patch that gives none gets the road's.
  double transition_m = 0.0;
};

/// A straight ramp: a tilted slab rising from floor level at its foot (x_m, y_m) along
/// heading_rad, followed by a flat top of top_length_m.
struct RampSpec {
  double x_m = 0.0, y_m = 0.0;  ///< Foot of the ramp, centre of its width [m].
  double heading_rad = 0.0;     ///< Uphill direction [rad].
  double angle_rad = 0.1047;    ///< Inclination [rad].
  double length_m = 2.0;        ///< Length along the slope [m].
  double width_m = 1.5;         ///< Width [m].
  double top_length_m = 1.0;    ///< Flat top after the slope [m] (0: none).
};

/// A box obstacle standing on the floor, there from the start or appearing at appear_s.
struct ObstacleSpec {
  double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;         ///< Centre and yaw [m, m, rad].
  double size_x_m = 0.2, size_y_m = 0.2, height_m = 0.1;  ///< Full sizes [m].
  double appear_s = 0.0;  ///< Twin time it appears [s]; before, it is absent (no contact, no
                          ///< echo); 0: there from the start.
};

/// The ground and its contact with the drive wheels.
struct RoadSpec {
  ContactKind contact = ContactKind::kMujoco;  ///< Drive-wheel contact model.
  double friction = 1.0;           ///< MuJoCo sliding friction coefficient of the floor [-].
  double theta = 1.0;              ///< Default road condition (1 dry, larger slippery) [-].
  double transition_m = 0.0;       ///< Default width of the blend at patch borders [m].
  TyreSpec tyre{};                 ///< Drive-wheel tyre parameters.
  std::vector<RoadPatch> patches;  ///< Later patches win where patches overlap.
  double slope_rad = 0.0;          ///< Whole ground tilted by this angle (gravity tilted) [rad].
  double slope_heading_rad = 0.0;  ///< World direction that points uphill [rad].
  std::vector<RampSpec> ramps;
  std::vector<ObstacleSpec> obstacles;
};

}  // namespace wheeltwin::scenario

namespace wheeltwin::input {

template <>
struct EnumNames<scenario::ContactKind> {
  static constexpr std::array<EnumName<scenario::ContactKind>, 3> table{{
      {scenario::ContactKind::kMujoco, "mujoco"},
      {scenario::ContactKind::kLugre, "lugre"},
      {scenario::ContactKind::kRelaxation, "relaxation"},
  }};
};

}  // namespace wheeltwin::input
