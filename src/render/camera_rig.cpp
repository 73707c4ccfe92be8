#include "camera_rig.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin_m = 0.8;  // room around the traces for the chair's outline
constexpr double kChaseDistance_m = 4.0;
constexpr double kChaseElevation_deg = -22.0;
constexpr double kChaseLookatHeight_m = 0.5;
}  // namespace

void Bounds2::add(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  x_min = std::min(x_min, x);
  x_max = std::max(x_max, x);
  y_min = std::min(y_min, y);
  y_max = std::max(y_max, y);
}

TopView setup_camera(const mjModel* m, CameraMode mode, const Bounds2& bounds, double aspect,
                     const std::string& fixed_name, mjvCamera& cam) {
  mjv_defaultCamera(&cam);
  Bounds2 b = bounds;
  if (b.empty()) b.add(0.0, 0.0);
  const double cx = 0.5 * (b.x_min + b.x_max);
  const double cy = 0.5 * (b.y_min + b.y_max);
  const double half_w = 0.5 * (b.x_max - b.x_min) + kMargin_m;
  const double half_h = 0.5 * (b.y_max - b.y_min) + kMargin_m;
  const double fovy_deg = m->vis.global.fovy;
  const double tan_half = std::tan(0.5 * fovy_deg * kPi / 180.0);

  // top-down: looking straight down, +x right and +y up in the image
  TopView view;
  view.lookat_x_m = cx;
  view.lookat_y_m = cy;
  view.fovy_deg = fovy_deg;
  view.distance_m = std::max(half_h, half_w / aspect) / tan_half;
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = cx;
  cam.lookat[1] = cy;
  cam.lookat[2] = 0.0;
  if (mode == CameraMode::top_down) {
    cam.distance = view.distance_m;
    cam.azimuth = 90.0;
    cam.elevation = -90.0;
    return view;
  }
  if (mode == CameraMode::fixed) {
    const int id = fixed_name.empty() ? -1 : mj_name2id(m, mjOBJ_CAMERA, fixed_name.c_str());
    if (id >= 0) {
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = id;
      return view;
    }
    // oblique view from the south-west, far enough to see the whole region
    cam.distance = 1.25 * std::max(half_h, half_w) / tan_half;
    cam.azimuth = 45.0;
    cam.elevation = -40.0;
    return view;
  }
  cam.distance = kChaseDistance_m;
  cam.elevation = kChaseElevation_deg;
  return view;
}

void follow_chair(double x_m, double y_m, double th_rad, mjvCamera& cam) {
  cam.lookat[0] = x_m;
  cam.lookat[1] = y_m;
  cam.lookat[2] = kChaseLookatHeight_m;
  cam.azimuth = th_rad * 180.0 / kPi;
}

}  // namespace wheeltwin::render
