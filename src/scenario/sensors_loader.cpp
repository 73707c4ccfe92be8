#include "sensors_loader.hpp"

#include <cmath>
#include <sstream>

namespace wheeltwin::scenario {

namespace {

// one table entry per field: the key is the field's name
#define WT_SENSOR_PARAM(group, field, lo, hi, exclusive, whole)                                       \
  SensorParamSpec {                                                                                   \
#group, #field,                                                                                   \
        [](const SensorSpec&                                                                          \
               s) noexcept { return s.group.field; },                                                 \
                                                   [](SensorSpec & s,                                 \
                                                      double                                          \
                                                          v) noexcept { s.group.field = v; }, lo,     \
                                                                                           hi,        \
                                                                                           exclusive, \
                                                                                           whole      \
  }

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

NumberRule rule_of(const SensorParamSpec& p) {
  return [p](double v) -> std::string {
    const bool low = p.min_exclusive ? v <= p.min_value : v < p.min_value;
    if (!low && v <= p.max_value && (!p.whole || v == std::floor(v))) return {};
    std::ostringstream s;
    s << (p.whole ? "must be a whole number in " : "must be in ") << (p.min_exclusive ? "(" : "[")
      << p.min_value << ", " << p.max_value << "]";
    return s.str();
  };
}

}  // namespace

const std::vector<SensorParamSpec>& sensor_parameters() {
  static const std::vector<SensorParamSpec> table = {
      WT_SENSOR_PARAM(encoder, ppr, 1.0, 1.0e5, false, true),
      WT_SENSOR_PARAM(encoder, quadrature, 1.0, 4.0, false, true),
      WT_SENSOR_PARAM(encoder, gear_ratio, 0.0, 1000.0, true, false),
      WT_SENSOR_PARAM(encoder, sample_rate_hz, 0.0, 1.0e5, true, false),
      WT_SENSOR_PARAM(gyro, noise_density_radps_per_rthz, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(gyro, bias_sigma_radps, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(gyro, bias_walk_radps_per_rts, 0.0, 0.1, false, false),
      WT_SENSOR_PARAM(gyro, scale_sigma, 0.0, 0.5, false, false),
      WT_SENSOR_PARAM(gyro, resolution_radps, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(gyro, range_radps, 0.0, 1000.0, true, false),
      WT_SENSOR_PARAM(accel, noise_density_mps2_per_rthz, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(accel, bias_sigma_mps2, 0.0, 5.0, false, false),
      WT_SENSOR_PARAM(accel, bias_walk_mps2_per_rts, 0.0, 0.1, false, false),
      WT_SENSOR_PARAM(accel, scale_sigma, 0.0, 0.5, false, false),
      WT_SENSOR_PARAM(accel, resolution_mps2, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(accel, range_mps2, 0.0, 2000.0, true, false),
      WT_SENSOR_PARAM(ahrs, sample_rate_hz, 0.0, 1000.0, true, false),
      WT_SENSOR_PARAM(ahrs, latency_s, 0.0, 0.1, false, false),
      WT_SENSOR_PARAM(ahrs, misalignment_sigma_rad, 0.0, 0.2, false, false),
      WT_SENSOR_PARAM(ahrs, attitude_noise_rad, 0.0, 0.2, false, false),
      WT_SENSOR_PARAM(ahrs, attitude_bias_sigma_rad, 0.0, 0.2, false, false),
      WT_SENSOR_PARAM(ahrs, yaw_drift_sigma_radps, 0.0, 0.1, false, false),
      WT_SENSOR_PARAM(ahrs, yaw_walk_rad_per_rts, 0.0, 0.1, false, false),
      WT_SENSOR_PARAM(ahrs, mag_time_constant_s, 0.0, 3600.0, false, false),
      WT_SENSOR_PARAM(ahrs, mag_heading_error_rad, 0.0, 0.5, false, false),
      WT_SENSOR_PARAM(ahrs, resolution_rad, 0.0, 0.1, false, false),
      WT_SENSOR_PARAM(ultrasound, period_s, 0.0, 10.0, true, false),
      WT_SENSOR_PARAM(ultrasound, cone_half_angle_rad, 0.0, 0.7, false, false),
      WT_SENSOR_PARAM(ultrasound, cone_rays, 0.0, 32.0, false, true),
      WT_SENSOR_PARAM(ultrasound, noise_m, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(ultrasound, dropout_probability, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(ultrasound, resolution_m, 0.0, 1.0, false, false),
      WT_SENSOR_PARAM(ultrasound, min_range_m, 0.0, 7.65, false, false),
      WT_SENSOR_PARAM(ultrasound, max_range_m, 0.0, 7.65, true, false),
      WT_SENSOR_PARAM(temperature, sample_rate_hz, 0.0, 1.0e5, true, false),
      WT_SENSOR_PARAM(temperature, offset_sigma_C, 0.0, 10.0, false, false),
      WT_SENSOR_PARAM(temperature, noise_C, 0.0, 10.0, false, false),
      WT_SENSOR_PARAM(temperature, resolution_C, 0.0, 10.0, false, false),
  };
  return table;
}

#undef WT_SENSOR_PARAM

SensorSpec read_sensors(MapReader& root, double timestep_s) {
  SensorSpec s;
  if (!root.has("sensors")) {
    root.node("sensors");
    return s;
  }
  MapReader r(root.node("sensors"), "sensors", root.log());
  s.model = r.enumeration("model", s.model);
  const std::vector<SensorParamSpec>& table = sensor_parameters();
  for (const char* group : {"encoder", "gyro", "accel", "ahrs", "ultrasound", "temperature"}) {
    MapReader g(r.node(group), r.child_path(group), root.log());
    for (const SensorParamSpec& p : table) {
      if (std::string(p.group) != group || !g.has(p.key)) continue;
      const YAML::Node n = g.self()[p.key];
      const double before = p.get(s);
      const double v = g.number(p.key, before, rule_of(p));
      p.set(s, v);
      // rules across keys, at the key given
      const std::string path = g.child_path(p.key);
      const std::string key = p.key;
      if (v != before && key.find("rate_hz") != std::string::npos && v > 1.0 / timestep_s + 1e-9) {
        root.log().add(n, path,
                       "must not exceed the physics rate 1/physics.timestep_s = " +
                           fmt(1.0 / timestep_s) + " Hz");
      }
      if (key == "period_s" && v < timestep_s - 1e-12) {
        root.log().add(n, path, "must be at least physics.timestep_s = " + fmt(timestep_s));
      }
      if (key == "quadrature" && v != 1.0 && v != 2.0 && v != 4.0) {
        root.log().add(n, path, "must be one of 1, 2, 4 (edges counted per pulse)");
      }
    }
    g.done();
  }
  if (s.ultrasound.min_range_m >= s.ultrasound.max_range_m) {
    const YAML::Node u = root.self()["sensors"]["ultrasound"];
    const YAML::Node at = u.IsMap() && u["min_range_m"].IsDefined() ? u["min_range_m"] : u;
    root.log().add(
        at, "sensors.ultrasound.min_range_m",
        "must be below sensors.ultrasound.max_range_m (" + fmt(s.ultrasound.max_range_m) + ")");
  }
  r.done();
  return s;
}

}  // namespace wheeltwin::scenario
