// Cameras of a rendering: top-down fitted to the scene area, chase behind the chair, fixed.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "wheeltwin/render/framing.hpp"
#include "wheeltwin/render/render_options.hpp"

namespace wheeltwin::render {

/// Sets up `cam` for `mode`: top_down looks straight down as `fitted` says; fixed uses the
/// model camera named `fixed_name` when present, else an oblique view from the south-west
/// over the fitted region; chase starts behind the chair (follow_chair moves it).
void setup_camera(const mjModel* m, CameraMode mode, const TopView& fitted,
                  const std::string& fixed_name, mjvCamera& cam);

/// Moves a chase camera behind a chair at (x_m, y_m) with heading th_rad, looking at its
/// centre, so that the chair stays in the middle of the scene area.
void follow_chair(double x_m, double y_m, double th_rad, mjvCamera& cam);

}  // namespace wheeltwin::render
