// MuJoCo's process-wide error and warning handlers. Its defaults print "Press Enter to exit",
// wait on stdin and exit(1) on an error, and write MUJOCO_LOG.TXT on a warning; the twin's
// handlers throw MujocoError instead and stay quiet on warnings (the twin reads the warning
// counters in mjData).
#pragma once

#include <stdexcept>

namespace wheeltwin::model {

/// A MuJoCo error (mju_error), thrown by the installed handler; what() is "MuJoCo: message".
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs the handlers (once; safe to call from any thread, any number of times).
void install_mujoco_handlers();

}  // namespace wheeltwin::model
