// How a scenario's controller is deployed: through the library alone (the default), through
// the chair runtime's own per-period code in the twin's process (SIL), or in a separate
// wheeltwin-controller process over the authenticated link on loopback (HIL).
#pragma once

#include <filesystem>
#include <string>

namespace wheeltwin::scenario {

/// The deployment path of the controller.
struct DeploySpec {
  std::string mode = "none";     ///< "none" (library only), "sil" or "hil".
  std::filesystem::path config;  ///< Runtime configuration (empty: config/chair.yaml).
};

}  // namespace wheeltwin::scenario
