// Writes a runtime configuration as the YAML that wheeltwin-controller loads, every value
// with enough digits to read back bit-identically (the HIL controller runs exactly the
// configuration the twin resolved).
#pragma once

#include <string>

#include "wheeltwin/runtime/runtime_config.hpp"

namespace wheeltwin::deploy {

/// The YAML text of config: controller, platform, loop, motor, safety, hardware and link.
/// runtime::parse_config of the text gives config back. Set-up only (allocates).
std::string config_yaml(const runtime::RuntimeConfig& config);

}  // namespace wheeltwin::deploy
