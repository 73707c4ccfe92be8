#include "wheeltwin/identify/params.hpp"

#include <sstream>
#include <stdexcept>

namespace wheeltwin::identify {

const std::vector<ParamDef>& param_defs() {
  static const std::vector<ParamDef> defs = {
      {"occupant_mass", "kg", "plant.occupant_kg", "accelerations (speed steps, chirps)", 1.0,
       250.0},
      {"inertia_scale", "-", "plant.inertia_scale",
       "yaw accelerations (turns on the spot, yaw chirps)", 0.1, 10.0},
      {"mu_s", "-", "road.tyre lugre.mu_s", "slip near the friction limit (braking on low grip)",
       0.01, 5.0},
      {"mu_c", "-", "road.tyre lugre.mu_c", "sliding (braking on low grip)", 0.01, 5.0},
      {"sigma0", "1/m", "road.tyre lugre.sigma0_per_m (the lateral one scaled with it)",
       "traction changes (steps, braking)", 1.0, 1e5},
      {"v_s", "m/s", "road.tyre lugre.v_s_mps", "slip speeds across the Stribeck range", 1e-3,
       10.0},
      {"motor_constant", "N m/A", "plant.motor_constant_scale (times the configured one)",
       "PWM in the log (SIL, HIL, the chair) and accelerations", 0.1, 10.0},
      {"wheel_damping", "N m s/rad", "plant.wheel_damping_Nms",
       "constant-speed runs at several speeds", 0.0, 10.0},
  };
  return defs;
}

std::vector<ParamDef> parse_param_list(const std::string& list) {
  std::vector<ParamDef> out;
  std::stringstream ss(list);
  std::string name;
  auto known = [] {
    std::string k;
    for (const ParamDef& d : param_defs()) k += (k.empty() ? "" : ", ") + d.name;
    return k;
  };
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    const ParamDef* found = nullptr;
    for (const ParamDef& d : param_defs())
      if (d.name == name) found = &d;
    if (!found)
      throw std::invalid_argument("--params: unknown parameter '" + name + "' (known: " + known() +
                                  ")");
    for (const ParamDef& d : out)
      if (d.name == name) throw std::invalid_argument("--params: '" + name + "' given twice");
    out.push_back(*found);
  }
  if (out.empty()) throw std::invalid_argument("--params: no parameter (known: " + known() + ")");
  return out;
}

double value_in(const ParamDef& def, const scenario::Scenario& s, const Nominal& nominal) {
  const control::lugre::Params& l = s.road.tyre.lugre.longitudinal;
  if (def.name == "occupant_mass") return s.plant.occupant_kg.value_or(nominal.occupant_kg);
  if (def.name == "inertia_scale") return s.plant.inertia_scale;
  if (def.name == "mu_s") return l.mu_s;
  if (def.name == "mu_c") return l.mu_c;
  if (def.name == "sigma0") return l.sigma0_per_m;
  if (def.name == "v_s") return l.v_s_mps;
  if (def.name == "motor_constant")
    return nominal.motor_constant_NmpA * s.plant.motor_constant_scale;
  if (def.name == "wheel_damping")
    return s.plant.wheel_damping_Nms.value_or(nominal.wheel_damping_Nms);
  throw std::logic_error("identify: no parameter " + def.name);
}

void apply(const ParamDef& def, double value, scenario::Scenario& s, const Nominal& nominal) {
  control::lugre::PatchParams& p = s.road.tyre.lugre;
  if (def.name == "occupant_mass") {
    s.plant.occupant_kg = value;
  } else if (def.name == "inertia_scale") {
    s.plant.inertia_scale = value;
  } else if (def.name == "mu_s") {
    p.longitudinal.mu_s = value;
  } else if (def.name == "mu_c") {
    p.longitudinal.mu_c = value;
  } else if (def.name == "sigma0") {
    p.sigma0_lat_per_m *= value / p.longitudinal.sigma0_per_m;
    p.longitudinal.sigma0_per_m = value;
  } else if (def.name == "v_s") {
    p.longitudinal.v_s_mps = value;
  } else if (def.name == "motor_constant") {
    s.plant.motor_constant_scale = value / nominal.motor_constant_NmpA;
  } else if (def.name == "wheel_damping") {
    s.plant.wheel_damping_Nms = value;
  } else {
    throw std::logic_error("identify: no parameter " + def.name);
  }
}

}  // namespace wheeltwin::identify
