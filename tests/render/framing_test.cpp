// Framing: for every bundled scenario's reference path, the top camera keeps the chair's
// bounding box inside the free scene area of the tile (no overlay covers it) at every
// frame, full width and side by side. Projection math only, no pixels rendered.
#include "wheeltwin/render/framing.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/scenario/reference_builder.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::render {
namespace {

using wheeltwin::testing::absolute;

constexpr double kFps = 30.0;
constexpr int kHudStrip_px = 100;  // about the HUD strip of a 720 p frame (5 text rows)

struct Model {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int root_adr = 0, root_body = 0;
  ~Model() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }
};

// poses the chair with its axle point P at (x, y) and heading th, and appends the eight
// corners of its world-aligned bounding box (of every chassis geom's bounding sphere)
void chair_box_corners(Model& c, double x, double y, double th, std::vector<double>& xyz) {
  mju_copy(c.d->qpos, c.m->qpos0, c.m->nq);
  c.d->qpos[c.root_adr] = x;
  c.d->qpos[c.root_adr + 1] = y;
  c.d->qpos[c.root_adr + 3] = std::cos(0.5 * th);
  c.d->qpos[c.root_adr + 4] = 0.0;
  c.d->qpos[c.root_adr + 5] = 0.0;
  c.d->qpos[c.root_adr + 6] = std::sin(0.5 * th);
  mj_kinematics(c.m, c.d);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int g = 0; g < c.m->ngeom; ++g) {
    if (c.m->body_rootid[c.m->geom_bodyid[g]] != c.root_body) continue;
    const double* p = c.d->geom_xpos + 3 * g;
    const double r = c.m->geom_rbound[g];
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i] - r);
      hi[i] = std::max(hi[i], p[i] + r);
    }
  }
  lo[2] = std::max(lo[2], 0.0);
  for (int k = 0; k < 8; ++k)
    xyz.insert(xyz.end(), {k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]});
}

std::unique_ptr<Model> load_model(const std::filesystem::path& file) {
  auto c = std::make_unique<Model>();
  char err[1000] = "";
  c->m = mj_loadXML(file.c_str(), nullptr, err, sizeof err);
  if (c->m == nullptr) return nullptr;
  c->d = mj_makeData(c->m);
  const int j = mj_name2id(c->m, mjOBJ_JOINT, "root");
  if (j < 0) return nullptr;
  c->root_adr = c->m->jnt_qposadr[j];
  c->root_body = c->m->jnt_bodyid[j];
  return c;
}

// corners of a rectangle along heading from `from` to `to`, half_width either side
void rectangle(double x, double y, double heading, double from, double to, double half_width,
               std::vector<double>& xy) {
  const double c = std::cos(heading), s = std::sin(heading);
  for (double a : {from, to})
    for (double b : {-half_width, half_width})
      xy.insert(xy.end(), {x + c * a - s * b, y + s * a + c * b});
}

TEST(Framing, EveryBundledScenarioKeepsTheChairInsideTheFreeSceneArea) {
  const std::filesystem::path root = WHEELTWIN_SOURCE_DIR "/scenarios";
  std::map<std::string, std::unique_ptr<Model>> models;
  int scenarios = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().string().find("/tuning/") != std::string::npos) continue;  // not runs
    for (const batch::RunSpec& run : batch::expand_file(entry.path())) {
      const scenario::Scenario& s = run.scenario;
      auto& model = models[s.model.string()];
      if (!model) model = load_model(s.model);
      ASSERT_TRUE(model) << s.model << " does not load or has no free joint root";
      auto built = scenario::build_reference(s.reference, s.initial_pose);
      ASSERT_TRUE(built.ok()) << entry.path();
      const auto& ref = *built.value();

      // the path of P over the run (the reference from the initial pose on), and the ramps
      // and obstacles
      std::vector<double> path = {s.initial_pose.x_m, s.initial_pose.y_m}, poses, extra;
      const int frames = static_cast<int>(std::floor(s.duration_s * kFps)) + 1;
      for (int k = 0; k < frames; ++k) {
        const auto pose = ref.at(k / kFps).pose;
        path.insert(path.end(), {pose[0], pose[1]});
        poses.insert(poses.end(), {pose[0], pose[1], pose[2]});
      }
      double extra_top = 0.0;
      for (const auto& o : s.road.obstacles) {
        rectangle(o.x_m, o.y_m, o.heading_rad, -0.5 * o.size_x_m, 0.5 * o.size_x_m,
                  0.5 * o.size_y_m, extra);
        extra_top = std::max(extra_top, o.height_m);
      }
      for (const auto& r : s.road.ramps) {
        rectangle(r.x_m, r.y_m, r.heading_rad, 0.0,
                  r.length_m * std::cos(r.angle_rad) + r.top_length_m, 0.5 * r.width_m, extra);
        extra_top = std::max(extra_top, r.length_m * std::sin(r.angle_rad));
      }
      const ChairExtent chair = chair_extent(model->m, model->root_body);
      poses.insert(poses.end(),
                   {s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad});

      // full width (one run) and half width (side by side) tiles of a 1280 x 720 frame
      for (const PixelRect tile : {PixelRect{0, 0, 1280, 720}, PixelRect{640, 0, 640, 720}}) {
        const TileLayout l = layout_tile(tile, true, kHudStrip_px);
        ASSERT_GT(l.scene.height, 200) << "the scene area is too small to be useful";
        EXPECT_EQ(l.scene.bottom, l.insets.bottom + l.insets.height) << "insets overlap the scene";
        EXPECT_EQ(l.hud.bottom, l.scene.bottom + l.scene.height) << "hud overlaps the scene";
        const TopView view =
            fit_top_view(path, 0.0, chair, extra, extra_top, l.scene, model->m->vis.global.fovy, 8);
        int outside = 0;
        double worst_u = 0, worst_v = 0, worst_t = 0;
        std::vector<double> corners;
        for (std::size_t i = 0; i + 2 < poses.size(); i += 3) {
          corners.clear();
          chair_box_corners(*model, poses[i], poses[i + 1], poses[i + 2], corners);
          for (std::size_t c = 0; c + 2 < corners.size(); c += 3) {
            double u = 0, v = 0;
            const bool in_front =
                project_top(view, corners[c], corners[c + 1], corners[c + 2], u, v);
            if (!in_front || !l.scene.contains(u, v)) {
              if (outside++ == 0) {
                worst_u = u;
                worst_v = v;
                worst_t = static_cast<double>(i / 3) / kFps;
              }
            }
          }
        }
        EXPECT_EQ(outside, 0) << entry.path().filename() << " (" << run.id << ") tile width "
                              << tile.width << ": a chair corner at t = " << worst_t
                              << " s projects to (" << worst_u << ", " << worst_v
                              << ") px, outside the scene area " << l.scene.left << "+"
                              << l.scene.width << " x " << l.scene.bottom << "+" << l.scene.height;
      }
      ++scenarios;
    }
  }
  EXPECT_GE(scenarios, 30) << "fewer bundled scenarios than expected were checked";
}

TEST(Framing, ProjectionOfTheLookatPointIsTheSceneCentre) {
  TopView v;
  v.lookat_x_m = 2.0;
  v.lookat_y_m = -1.0;
  v.distance_m = 10.0;
  v.fovy_deg = 45.0;
  v.viewport = PixelRect{100, 50, 400, 300};
  double u = 0, w = 0;
  ASSERT_TRUE(project_top(v, 2.0, -1.0, 0.0, u, w));
  EXPECT_WITHIN(u, 300.0, absolute(1e-9));
  EXPECT_WITHIN(w, 200.0, absolute(1e-9));
  // a point tan(fovy / 2) * distance north of the centre is at the top edge
  ASSERT_TRUE(project_top(v, 2.0, -1.0 + 10.0 * std::tan(22.5 * M_PI / 180.0), 0.0, u, w));
  EXPECT_WITHIN(w, 350.0, absolute(1e-9));
  EXPECT_FALSE(project_top(v, 0.0, 0.0, 10.0, u, w)) << "a point at the camera's height";
}

TEST(Framing, WithoutTheHudTheSceneFillsTheTile) {
  const TileLayout l = layout_tile(PixelRect{0, 0, 640, 480}, false, 100);
  EXPECT_EQ(l.scene.width, 640);
  EXPECT_EQ(l.scene.height, 480);
}

}  // namespace
}  // namespace wheeltwin::render
