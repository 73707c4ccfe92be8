// How a scenario's controller is deployed: through the library alone (the default), through
// the chair runtime's own per-period code in the twin's process (SIL), or in a separate
// wheeltwin-controller process over the authenticated link on loopback (HIL).
#pragma once

#include <filesystem>
#include <optional>

#include "wheeltwin/input/enum_names.hpp"

namespace wheeltwin::scenario {

/// The deployment path: `deploy.mode`.
enum class DeployMode {
  kNone,  ///< "none": the controller library alone, in the twin's process.
  kSil,   ///< "sil": the chair runtime's per-period code in the twin's process.
  kHil,   ///< "hil": a wheeltwin-controller process over the link on loopback.
};

/// What the host sends the runtime: `deploy.command`.
enum class DeployCommand {
  kTrajectory,  ///< "trajectory": reference frames; the runtime's law follows the path.
  kVelocity,    ///< "velocity": (v, w) commands, as a joystick or teleoperation host.
};

/// The deployment path of the controller.
struct DeploySpec {
  DeployMode mode = DeployMode::kNone;  ///< Library only, SIL or HIL.
  std::filesystem::path config;         ///< Runtime configuration (empty: chair/config/chair.yaml).
  /// HIL only: start the controller on `config` unchanged (its key file, its link
  /// addresses, its controller and gains) instead of a generated copy with the scenario's
  /// controller; the twin plays the sub-controller and the host at the file's peer addresses.
  bool config_as_is = false;
  /// HIL only: the host is another process (wheeltwin-host) at the configuration's link.host
  /// peer address, holding its link.key_file; the twin plays the sub-controller alone and
  /// sends no commands.
  bool external_host = false;
  /// Run a reference the runtime's limits cannot follow (its status will say `limited`)
  /// instead of refusing it before the run.
  bool allow_limited = false;
  /// What the host sends the runtime; not given: trajectory, unless a command fault other
  /// than `off` is scripted (those act on velocity commands).
  std::optional<DeployCommand> command;
  int command_line = 0;  ///< Line of deploy.command (0: not given).
  int line = 0;          ///< Line of the `deploy` key in the file (0: not given), for errors.

  /// True when the controller runs through the chair runtime (sil or hil).
  bool deployed() const noexcept { return mode != DeployMode::kNone; }
};

}  // namespace wheeltwin::scenario

namespace wheeltwin::input {

template <>
struct EnumNames<scenario::DeployMode> {
  static constexpr std::array<EnumName<scenario::DeployMode>, 3> table{{
      {scenario::DeployMode::kNone, "none"},
      {scenario::DeployMode::kSil, "sil"},
      {scenario::DeployMode::kHil, "hil"},
  }};
};

template <>
struct EnumNames<scenario::DeployCommand> {
  static constexpr std::array<EnumName<scenario::DeployCommand>, 2> table{{
      {scenario::DeployCommand::kTrajectory, "trajectory"},
      {scenario::DeployCommand::kVelocity, "velocity"},
  }};
};

}  // namespace wheeltwin::input
