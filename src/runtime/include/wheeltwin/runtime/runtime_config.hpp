// The chair's runtime configuration: law and gains, platform, loop limits, motor model,
// safety limits, sensor plausibility bounds, hardware backend and link, loaded from YAML and
// validated. Every error names the place: "file:line:column: key.path = value: rule".
#pragma once

#include <span>
#include <stdexcept>
#include <string>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"
#include "wheeltwin/runtime/motor_model.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"
#include "wheeltwin/runtime/sensor_monitor.hpp"

namespace wheeltwin::runtime {

/// Which hardware backend the runtime drives.
enum class Backend { kSim, kLink };

/// The resolved configuration. Gain names in `gains` view the law's static GainSpec names.
struct RuntimeConfig {
  std::string law = "kanayama";     ///< controller.type: a name of control::law_names().
  control::GainSet gains{};         ///< controller.gains, then the top-level gains: override.
  control::LoopConfig loop{};       ///< platform: and loop: sections.
  MotorParams motor{};              ///< motor: section.
  SafetyLimits safety{};            ///< safety: section.
  SensorLimits sensors{};           ///< sensors: section (plausibility bounds).
  Backend backend = Backend::kSim;  ///< hardware.backend: sim or link.
  std::string key_file;  ///< link.key_file (required by the link backend and the host link).
  std::string key_file_location;  ///< "file:line:column" of link.key_file, for its errors.
  EndpointConfig host_link{};     ///< link.host: commands in, telemetry out.
  EndpointConfig chair_link{};    ///< link.chair: sensors in, actuation out (link backend).
};

/// One number of a numeric configuration section: its key, its allowed range and where it
/// lives in a RuntimeConfig.
struct ConfigNumber {
  const char* key;
  double min, max;
  double& (*at)(RuntimeConfig& config);
};

/// A section made of numbers only (platform, loop, motor, safety, sensors).
struct ConfigSection {
  const char* name;
  std::span<const ConfigNumber> numbers;
};

/// The numeric sections in file order: what the loader accepts and the twin's HIL
/// configuration writer writes, from one table.
std::span<const ConfigSection> numeric_sections() noexcept;

/// A configuration error; what() is "file:line:column: key.path = value: rule".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses text (named `name` in messages). Throws ConfigError. Set-up only.
RuntimeConfig parse_config(const std::string& text, const std::string& name);
/// Reads and parses the file at path. Throws ConfigError.
RuntimeConfig load_config(const std::string& path);
/// Applies a gains file (`gains:` mapping name -> number, as `wheeltwin tune` writes
/// best_gains.yaml) on top of config. Throws ConfigError.
void apply_gains_file(const std::string& path, RuntimeConfig* config);

}  // namespace wheeltwin::runtime
