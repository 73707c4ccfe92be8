#include "wheeltwin/model/mujoco_handlers.hpp"

#include <mujoco/mujoco.h>

#include <mutex>
#include <string>

namespace wheeltwin::model {
namespace {

// MuJoCo must not continue after an error: the handler does not return, it throws
[[noreturn]] void throwing_error(const char* message) {
  throw MujocoError(std::string("MuJoCo: ") + (message ? message : "unknown error"));
}

void quiet_warning(const char*) {}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwing_error;
    mju_user_warning = quiet_warning;
  });
}

}  // namespace wheeltwin::model
