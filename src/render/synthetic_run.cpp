#include "wheeltwin/render/synthetic_run.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "wheeltwin/common/timeseries_column_names.hpp"

namespace wheeltwin::render {

namespace {

namespace column = common::column;

// the box chair: chassis with free joint root at P, two spinning drive wheels, a caster
constexpr const char* kModel = R"(<mujoco model="synthetic_chair">
  <visual><global offwidth="1280" offheight="720"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".55 .55 .55" rgb2=".45 .45 .45"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="12 12 0.1" material="grid"/>
    <body name="chassis" pos="0 0 0.17">
      <freejoint name="root"/>
      <geom name="frame" type="box" pos="0.1 0 0.18" size="0.35 0.3 0.1" rgba="0 1 0 1"/>
      <body name="wheel_right" pos="0 -0.34 0">
        <joint name="spin_r" type="hinge" axis="0 1 0"/>
        <geom type="cylinder" size="0.17 0.03" euler="90 0 0" rgba=".1 .1 .1 1"/>
      </body>
      <body name="wheel_left" pos="0 0.34 0">
        <joint name="spin_l" type="hinge" axis="0 1 0"/>
        <geom type="cylinder" size="0.17 0.03" euler="90 0 0" rgba=".1 .1 .1 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

// pose of P and heading at time t on the circle
void pose_at(const SyntheticRunSpec& s, double t, double& px, double& py, double& th) {
  const double w = s.speed_mps / s.radius_m;
  th = w * t;
  px = s.radius_m * std::sin(th);
  py = s.radius_m * (1.0 - std::cos(th)) + s.offset_y_m;
}

}  // namespace

bool write_synthetic_run(const std::filesystem::path& dir, const SyntheticRunSpec& s,
                         std::string& error) {
  std::filesystem::create_directories(dir);
  const auto model = s.model.empty() ? std::filesystem::absolute(dir / "model.xml")
                                     : std::filesystem::absolute(s.model);
  if (s.model.empty()) std::ofstream(model) << kModel;

  // qpos layout of the model: qpos0, the root's address and the wheel hinges' addresses
  char err[1000] = "";
  mjModel* m = mj_loadXML(model.c_str(), nullptr, err, sizeof err);
  if (m == nullptr) {
    error = model.string() + ": " + err;
    return false;
  }
  std::vector<double> qpos(m->qpos0, m->qpos0 + m->nq);
  int root = mj_name2id(m, mjOBJ_JOINT, "root");
  const auto hinge = [&](const char* a, const char* b) {
    int id = mj_name2id(m, mjOBJ_JOINT, a);
    if (id < 0) id = mj_name2id(m, mjOBJ_JOINT, b);
    return id >= 0 ? m->jnt_qposadr[id] : -1;
  };
  const int adr_r = hinge("wheel_right_joint", "spin_r");
  const int adr_l = hinge("wheel_left_joint", "spin_l");
  const int root_adr = root >= 0 && m->jnt_type[root] == mjJNT_FREE ? m->jnt_qposadr[root] : -1;
  const double axle_height = root_adr >= 0 ? qpos[root_adr + 2] : 0.0;
  mj_deleteModel(m);
  if (root_adr < 0) {
    error = model.string() + ": no free joint named root";
    return false;
  }

  // time series and replay rows at the log rate
  std::ofstream ts(dir / "timeseries.csv");
  std::ofstream rp(dir / "replay.csv");
  // the columns a run writes up to ctrl_status, without z, P and the load solve
  const char* const header[] = {column::t_s,
                                column::ref_x_m,
                                column::ref_y_m,
                                column::ref_th_rad,
                                column::ref_v_mps,
                                column::ref_w_radps,
                                column::x_m,
                                column::y_m,
                                column::th_rad,
                                column::v_mps,
                                column::w_radps,
                                column::e_x_m,
                                column::e_y_m,
                                column::e_th_rad,
                                column::pos_err_m,
                                column::wheel_speed_r_radps,
                                column::wheel_speed_l_radps,
                                column::tau_r_Nm,
                                column::tau_l_Nm,
                                column::fn_r_N,
                                column::fn_l_N,
                                column::slip_r_mps,
                                column::slip_l_mps,
                                column::theta_r,
                                column::theta_l,
                                column::ctrl_status};
  for (std::size_t i = 0; i < std::size(header); ++i) ts << (i ? "," : "") << header[i];
  ts << "\n";
  rp << "t_s";
  for (std::size_t i = 0; i < qpos.size(); ++i) rp << ",qpos_" << i;
  rp << "\n";
  const double w = s.speed_mps / s.radius_m;
  const double wheel_r = 0.17;
  const double half_track = 0.34;
  const int n = static_cast<int>(std::floor(s.duration_s * s.log_rate_hz + 1e-9)) + 1;
  char line[1024];
  for (int k = 0; k < n; ++k) {
    const double t = k / s.log_rate_hz;
    double px, py, th, rpx, rpy, rth;
    pose_at(s, t, px, py, th);
    pose_at(s, t + s.lag_s, rpx, rpy, rth);
    const double x = px + s.d_m * std::cos(th), y = py + s.d_m * std::sin(th);
    const double rx = rpx + s.d_m * std::cos(rth), ry = rpy + s.d_m * std::sin(rth);
    // error of P in the body frame
    const double dx = rpx - px, dy = rpy - py;
    const double ex = std::cos(th) * dx + std::sin(th) * dy;
    const double ey = -std::sin(th) * dx + std::cos(th) * dy;
    const double eth = std::remainder(rth - th, 2.0 * M_PI);
    const double wr = (s.speed_mps + half_track * w) / wheel_r;
    const double wl = (s.speed_mps - half_track * w) / wheel_r;
    const double theta = x > 1.0 ? 2.0 : 1.0;
    std::snprintf(line, sizeof line,
                  "%.4f,%.6f,%.6f,%.6f,%.4f,%.4f,%.6f,%.6f,%.6f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,"
                  "%.4f,%.4f,%.3f,%.3f,%.2f,%.2f,%.5f,%.5f,%.2f,%.2f,0\n",
                  t, rx, ry, std::remainder(rth, 2 * M_PI), s.speed_mps, w, x, y,
                  std::remainder(th, 2 * M_PI), s.speed_mps, w, ex, ey, eth, std::hypot(ex, ey), wr,
                  wl, 5.0 + std::sin(t), 4.0 + std::cos(t), 520.0 + 10 * std::sin(t),
                  500.0 - 10 * std::sin(t), 0.01 * std::sin(3 * t), -0.01 * std::sin(3 * t), theta,
                  theta);
    ts << line;
    // root: P at axle height, yaw quaternion; wheel angles
    qpos[root_adr] = px;
    qpos[root_adr + 1] = py;
    qpos[root_adr + 2] = axle_height;
    qpos[root_adr + 3] = std::cos(0.5 * th);
    qpos[root_adr + 4] = 0.0;
    qpos[root_adr + 5] = 0.0;
    qpos[root_adr + 6] = std::sin(0.5 * th);
    if (adr_r >= 0) qpos[adr_r] = wr * t;
    if (adr_l >= 0) qpos[adr_l] = wl * t;
    rp << t;
    for (double q : qpos) {
      std::snprintf(line, sizeof line, ",%.7g", q);
      rp << line;
    }
    rp << "\n";
  }

  // summary and road description
  nlohmann::json summary = {{"scenario", {{"name", "synthetic"}, {"file", ""}, {"sha256", ""}}},
                            {"model", model.string()},
                            {"controller", s.controller},
                            {"status", "ok"},
                            {"cause", ""},
                            {"metrics", nlohmann::json::object()}};
  std::ofstream(dir / "summary.json") << summary.dump(2);
  if (s.road) {
    nlohmann::json road = {
        {"patches",
         {{{"vertices_m", {{1.0, -0.5}, {2.5, -0.5}, {2.5, 1.0}, {1.0, 1.0}}}, {"theta", 2.0}},
          {{"vertices_m", {{-1.5, 1.5}, {-0.5, 1.2}, {0.0, 2.0}, {-0.7, 2.8}, {-1.6, 2.4}}},
           {"theta", 4.0}}}},
        {"theta", 1.0},
        {"ramps",
         {{{"footprint_m", {{-2.5, -0.5}, {-1.8, -0.5}, {-1.8, 0.5}, {-2.5, 0.5}}},
           {"x_m", -2.5},
           {"y_m", 0.0},
           {"heading_rad", 0.0},
           {"angle_rad", 0.1},
           {"length_m", 0.5},
           {"width_m", 1.0},
           {"top_length_m", 0.2}}}},
        {"obstacles",
         {{{"footprint_m", {{2.8, 2.6}, {3.2, 2.6}, {3.2, 3.0}, {2.8, 3.0}}},
           {"height_m", 0.3},
           {"appear_s", 0.0}},
          {{"footprint_m", {{-3.2, 2.6}, {-2.8, 2.6}, {-2.8, 3.0}, {-3.2, 3.0}}},
           {"height_m", 0.3},
           {"appear_s", 1.0}}}}};
    std::ofstream(dir / "road.json") << road.dump(2);
  }
  if (!ts || !rp) {
    error = dir.string() + ": cannot write the synthetic run";
    return false;
  }
  return true;
}

}  // namespace wheeltwin::render
