// The parameters `wheeltwin identify` fits: each one's name, unit, where it lives in a
// scenario (plant:, road.tyre, the twin's motor model) and its nominal value there.
#pragma once

#include <string>
#include <vector>

#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::identify {

/// One identifiable parameter.
struct ParamDef {
  std::string name;     ///< The --params name.
  std::string unit;     ///< Unit of its value.
  std::string key;      ///< The scenario key (or tyre-file key) it sets.
  std::string excites;  ///< What a log needs for it to be identifiable.
  double lower = 0.0;   ///< Bounds of the value (the fit stays inside).
  double upper = 0.0;
};

/// Every parameter, in the order the outputs list them.
const std::vector<ParamDef>& param_defs();

/// The definitions of the comma-separated names in list, in list's order. Throws
/// std::invalid_argument naming an unknown or repeated name and the known ones.
std::vector<ParamDef> parse_param_list(const std::string& list);

/// The nominal values the twin had for s: what the rollouts start from.
struct Nominal {
  double occupant_kg = 0.0;          ///< The model's occupant mass [kg].
  double motor_constant_NmpA = 0.0;  ///< The configured motor torque constant [N m/A].
  double wheel_damping_Nms = 0.0;    ///< The model's drive-wheel hinge damping [N m s/rad].
};

/// The value of def in s (the scenario's own value, else nominal's).
double value_in(const ParamDef& def, const scenario::Scenario& s, const Nominal& nominal);

/// Sets def's key in s to value.
void apply(const ParamDef& def, double value, scenario::Scenario& s, const Nominal& nominal);

}  // namespace wheeltwin::identify
