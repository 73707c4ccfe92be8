// The chair's runtime configuration: law and gains, platform, loop limits, motor model,
// safety limits, sensor plausibility bounds, hardware backend, local reset inputs and link, loaded
// from YAML and validated. Every error names the place: "file:line:column: key.path = value: rule".
#pragma once

#include <span>
#include <string>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"
#include "wheeltwin/runtime/local_reset.hpp"
#include "wheeltwin/runtime/log_writer.hpp"
#include "wheeltwin/runtime/motor_model.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"
#include "wheeltwin/runtime/sensor_monitor.hpp"

namespace wheeltwin::runtime {

/// Which hardware backend the runtime drives.
enum class Backend { kSim, kLink };

/// The flight recorder (logging: section; flight_recorder.hpp, docs/log-format.md).
struct LoggingConfig {
  std::string path;                   ///< logging.path: file or directory; empty: no log.
  flightlog::WriterOptions writer{};  ///< max_file_mb, max_files, ring_records.
};

/// The resolved configuration. Gain names in `gains` view the law's static GainSpec names.
struct RuntimeConfig {
  std::string source;            ///< The configuration's file (or the name given to parse).
  std::string law = "kanayama";  ///< controller.type: a name of control::law_names().
  control::GainSet gains{};      ///< controller.gains, then the top-level gains: override.
  std::string gains_source = "the law's defaults";  ///< Where the gains in effect come from.
  control::LoopConfig loop{};                       ///< platform: and loop: sections.
  MotorParams motor{};                              ///< motor: section.
  SafetyLimits safety{};                            ///< safety: section.
  SensorLimits sensors{};                           ///< sensors: section (plausibility bounds).
  Backend backend = Backend::kSim;                  ///< hardware.backend: sim or link.
  bool backend_explicit = false;                    ///< True when the file names hardware.backend.
  std::string key_file;  ///< link.key_file (required by the link backend and the host link); a
                         ///< relative path is taken from the configuration file's folder.
  std::string key_file_location;   ///< "file:line:column" of link.key_file, for its errors.
  EndpointConfig host_link{};      ///< link.host: commands in, telemetry out.
  EndpointConfig chair_link{};     ///< link.chair: sensors in, actuation out (link backend).
  LocalResetConfig local_reset{};  ///< local_reset: where the local reset comes from.
  LoggingConfig logging{};         ///< logging: the flight recorder.
  std::string config_name;         ///< The name the configuration was parsed under (its file).
  std::string config_text;         ///< The text it was parsed from (for the flight log's header).
  std::string gains_file_text;     ///< The text of the gains file applied on top, if any.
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

/// Parses text (named `name` in messages). Throws input::SetupError, located as
/// "file:line:column: key.path = value: rule". Set-up only.
RuntimeConfig parse_config(const std::string& text, const std::string& name);
/// Reads and parses the file at path. Throws input::SetupError.
RuntimeConfig load_config(const std::string& path);
/// Applies a gains file (the gains format of wheeltwin/gains/gains_file.hpp, as `wheeltwin
/// tune` writes best_gains.yaml) on top of config. The file's law must be config's law.
/// Throws input::SetupError.
void apply_gains_file(const std::string& path, RuntimeConfig* config);

}  // namespace wheeltwin::runtime
