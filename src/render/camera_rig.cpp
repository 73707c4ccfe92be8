#include "camera_rig.hpp"

#include <cmath>

namespace wheeltwin::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kChaseDistance_m = 4.0;
constexpr double kChaseElevation_deg = -22.0;
constexpr double kChaseLookatHeight_m = 0.5;
constexpr double kObliqueAzimuth_deg = 45.0;
constexpr double kObliqueElevation_deg = -40.0;
constexpr double kObliqueFill = 0.95;  // the fitted region fills at most this share of the view

// the smallest distance at which a camera looking at the region's centre from azimuth and
// elevation sees every corner of the region (floor to top) inside the viewport
double fit_oblique(const TopView& v, double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kPi / 180.0, el = elevation_deg * kPi / 180.0;
  const double f[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  // right = f x z, up = right x f
  double r[3] = {f[1], -f[0], 0.0};
  const double rn = std::hypot(r[0], r[1]);
  r[0] /= rn;
  r[1] /= rn;
  const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2],
                       r[0] * f[1] - r[1] * f[0]};
  const double tan_half = std::tan(0.5 * v.fovy_deg * kPi / 180.0);
  const double aspect = static_cast<double>(v.viewport.width) / std::max(1, v.viewport.height);
  const double c[3] = {v.lookat_x_m, v.lookat_y_m, 0.0};
  const auto fits = [&](double dist) {
    for (int k = 0; k < 8; ++k) {
      const double p[3] = {k & 1 ? v.x_max_m : v.x_min_m, k & 2 ? v.y_max_m : v.y_min_m,
                           k & 4 ? v.top_m : 0.0};
      double d[3];
      for (int i = 0; i < 3; ++i) d[i] = p[i] - (c[i] - dist * f[i]);
      const double zc = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
      if (zc <= 0.0) return false;
      const double xc = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
      const double yc = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
      if (std::abs(yc) > kObliqueFill * zc * tan_half ||
          std::abs(xc) > kObliqueFill * zc * tan_half * aspect)
        return false;
    }
    return true;
  };
  double lo = 0.1, hi = 1.0;
  while (!fits(hi) && hi < 1e4) hi *= 2.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  return hi;
}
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
    cam.distance = fit_oblique(fitted, kObliqueAzimuth_deg, kObliqueElevation_deg);
    cam.azimuth = kObliqueAzimuth_deg;
    cam.elevation = kObliqueElevation_deg;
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
