// The road a run writes (contact::road_json) is the road the renderer draws: patches,
// ramps and obstacles as solids, and an appearing obstacle only from its time on.
#include <gtest/gtest.h>

#include <fstream>

#include "render_test_support.hpp"
#include "scene_decor.hpp"
#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/render/run_record.hpp"
#include "wheeltwin/render/synthetic_run.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::render {
namespace {

using wheeltwin::render::test_support::TempDir;
using wheeltwin::testing::absolute;

scenario::RoadSpec road_with_everything() {
  scenario::RoadSpec road;
  scenario::RoadPatch ice;
  ice.name = "ice";
  ice.theta = 5.0;
  ice.vertices_m = {{3.0, -2.0}, {6.0, -2.0}, {6.0, 2.0}, {3.0, 2.0}};
  road.patches.push_back(ice);
  scenario::RampSpec ramp;  // foot at (1, 0), uphill +y, 2 m at 6 deg, 1 m top, 1.5 m wide
  ramp.x_m = 1.0;
  ramp.heading_rad = 0.5 * 3.14159265358979323846;
  ramp.angle_rad = 0.10472;
  road.ramps.push_back(ramp);
  scenario::ObstacleSpec box;  // 0.4 x 0.2 m at (4, 1), appearing at 2 s
  box.x_m = 4.0;
  box.y_m = 1.0;
  box.size_x_m = 0.4;
  box.size_y_m = 0.2;
  box.appear_s = 2.0;
  road.obstacles.push_back(box);
  return road;
}

// a synthetic run in dir/run with road_json_text as its road.json, loaded for rendering
bool load_with_road(const TempDir& dir, const std::string& road_json_text, RunRecord& rec,
                    std::string& error) {
  SyntheticRunSpec spec;
  spec.road = false;
  if (!write_synthetic_run(dir.path / "run", spec, error)) return false;
  std::ofstream(dir.path / "run" / "road.json") << road_json_text;
  return load_run(dir.path / "run", rec, error);
}

TEST(RoadJson, TheRendererReadsTheRoadARunWrites) {
  TempDir tmp("road_json");
  RunRecord rec;
  std::string error;
  ASSERT_TRUE(load_with_road(tmp, contact::road_json(road_with_everything()), rec, error)) << error;

  ASSERT_EQ(rec.patches.size(), 1u);
  EXPECT_EQ(rec.patches[0].xy_m, (std::vector<double>{3, -2, 6, -2, 6, 2, 3, 2}));
  EXPECT_EQ(rec.patches[0].theta, 5.0);
  // the ramp covers x 0.25..1.75 from its foot y = 0 to y = 2 cos(6 deg) + 1 m
  ASSERT_EQ(rec.ramps.size(), 1u);
  ASSERT_EQ(rec.ramps[0].xy_m.size(), 8u);
  const double far_y = 2.0 * std::cos(0.10472) + 1.0;
  const double ramp_corners[8] = {1.75, 0.0, 1.75, far_y, 0.25, far_y, 0.25, 0.0};
  for (int k = 0; k < 8; ++k) EXPECT_WITHIN(rec.ramps[0].xy_m[k], ramp_corners[k], absolute(1e-9));
  ASSERT_EQ(rec.obstacles.size(), 1u);
  const double box_corners[8] = {3.8, 0.9, 4.2, 0.9, 4.2, 1.1, 3.8, 1.1};
  for (int k = 0; k < 8; ++k)
    EXPECT_WITHIN(rec.obstacles[0].xy_m[k], box_corners[k], absolute(1e-9));
  EXPECT_EQ(rec.obstacles[0].appear_s, 2.0);

  EXPECT_WITHIN(rec.obstacles[0].height_m, 0.1, absolute(1e-12));
  EXPECT_WITHIN(rec.ramps[0].length_m, 2.0, absolute(1e-12));
  EXPECT_WITHIN(rec.ramps[0].angle_rad, 0.10472, absolute(1e-12));

  // the ramp is two solid boxes (slope and top); the appearing obstacle a dashed footprint
  // outline before 2 s and a solid box of its height from 2 s on
  RoadGeoms geoms;
  build_road_geoms(rec.patches, rec.ramps, rec.obstacles, FloorLight{}, geoms);
  mjvScene scn;
  mjv_defaultScene(&scn);
  std::vector<mjvGeom> buffer(geoms.geoms.size());
  scn.geoms = buffer.data();
  scn.maxgeom = static_cast<int>(buffer.size());
  const auto shown = [&](double t, int type, double min_height_m) {
    scn.ngeom = 0;
    append_road(geoms, t, scn);
    int n = 0;
    for (int i = 0; i < scn.ngeom; ++i)
      n += scn.geoms[i].type == type && 2 * scn.geoms[i].size[2] >= min_height_m - 1e-6;
    return n;
  };
  // boxes at least 9 cm tall: the ramp's two, then the obstacle's too
  EXPECT_EQ(shown(1.9, mjGEOM_BOX, 0.09), 2);
  EXPECT_EQ(shown(2.0, mjGEOM_BOX, 0.09), 3);
  EXPECT_GE(shown(1.9, mjGEOM_LINE, 0.0), 4) << "no footprint outline before it appears";
  EXPECT_EQ(shown(2.0, mjGEOM_LINE, 0.0), 0);
}

TEST(RoadJson, AMalformedFootprintNamesTheFileTheEntryAndTheKey) {
  TempDir tmp("road_json_bad");
  RunRecord rec;
  std::string error;
  EXPECT_FALSE(load_with_road(
      tmp, R"({"patches": [], "obstacles": [{"footprint_m": [[0, 0], [1, 0]]}]})", rec, error));
  EXPECT_NE(error.find("road.json: obstacles[0].footprint_m must be a list of at least 3"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace wheeltwin::render
