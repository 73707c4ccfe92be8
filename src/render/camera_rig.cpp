#include "camera_rig.hpp"

#include <cmath>

namespace wheeltwin::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kChaseDistance_m = 4.0;
constexpr double kChaseElevation_deg = -22.0;
constexpr double kChaseLookatHeight_m = 0.5;
constexpr double kObliqueShare = 0.75;  // the oblique view's distance against the top view's
}  // namespace

void setup_camera(const mjModel* m, CameraMode mode, const TopView& fitted,
                  const std::string& fixed_name, mjvCamera& cam) {
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = fitted.lookat_x_m;
  cam.lookat[1] = fitted.lookat_y_m;
  cam.lookat[2] = 0.0;
  if (mode == CameraMode::top_down) {
    // looking straight down, +x right and +y up in the image
    cam.distance = fitted.distance_m;
    cam.azimuth = 90.0;
    cam.elevation = -90.0;
    return;
  }
  if (mode == CameraMode::fixed) {
    const int id = fixed_name.empty() ? -1 : mj_name2id(m, mjOBJ_CAMERA, fixed_name.c_str());
    if (id >= 0) {
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = id;
      return;
    }
    // oblique view from the south-west over the fitted region
    cam.distance = kObliqueShare * fitted.distance_m;
    cam.azimuth = 45.0;
    cam.elevation = -40.0;
    return;
  }
  cam.distance = kChaseDistance_m;
  cam.elevation = kChaseElevation_deg;
}

void follow_chair(double x_m, double y_m, double th_rad, mjvCamera& cam) {
  cam.lookat[0] = x_m;
  cam.lookat[1] = y_m;
  cam.lookat[2] = kChaseLookatHeight_m;
  cam.azimuth = th_rad * 180.0 / kPi;
}

}  // namespace wheeltwin::render
