// Cameras of a rendering: top-down fitted to the scene, chase behind the chair, fixed.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "wheeltwin/render/frame_renderer.hpp"
#include "wheeltwin/render/render_options.hpp"

namespace wheeltwin::render {

/// Axis-aligned bounds in the floor plane [m].
struct Bounds2 {
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  void add(double x, double y);
  bool empty() const { return x_min > x_max; }
};

/// Sets up `cam` for `mode` over the floor region `bounds` seen in a viewport of aspect
/// width/height. For CameraMode::fixed a model camera named `fixed_name` is used when present.
/// Returns the top view (meaningful for top_down).
TopView setup_camera(const mjModel* m, CameraMode mode, const Bounds2& bounds, double aspect,
                     const std::string& fixed_name, mjvCamera& cam);

/// Moves a chase camera behind a chair at (x_m, y_m) with heading th_rad.
void follow_chair(double x_m, double y_m, double th_rad, mjvCamera& cam);

}  // namespace wheeltwin::render
