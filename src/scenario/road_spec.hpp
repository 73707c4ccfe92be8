// The road: the ground under the chair and the contact model of the drive wheels.
#pragma once

#include <string>

namespace wheeltwin::scenario {

/// The ground and its contact with the drive wheels.
struct RoadSpec {
  std::string contact = "mujoco";  ///< Contact model of the drive wheels.
  double friction = 1.0;           ///< MuJoCo sliding friction coefficient of the floor [-].
};

}  // namespace wheeltwin::scenario
