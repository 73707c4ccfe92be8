// MuJoCo's handlers: an error throws (its default prints "Press Enter to exit", waits on stdin
// and exits), a warning stays quiet.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>

#include "wheeltwin/model/mujoco_handlers.hpp"

namespace wheeltwin::sim {
namespace {

TEST(MujocoHandlers, AnErrorThrowsWithMujocosMessageInsteadOfWaitingOnStdin) {
  model::install_mujoco_handlers();
  try {
    mju_error_i("offscreen buffer of %d pixels", 400000000);
    FAIL() << "mju_error returned";
  } catch (const model::MujocoError& e) {
    EXPECT_EQ(std::string(e.what()), "MuJoCo: offscreen buffer of 400000000 pixels");
  }
  mju_warning("a warning");  // quiet: no MUJOCO_LOG.TXT, no exception
}

}  // namespace
}  // namespace wheeltwin::sim
