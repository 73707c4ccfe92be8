// Road conditions: patches, their border blend, and the validation of the `road` block.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/road_loader.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using wheeltwin::testing::absolute;
namespace input = wheeltwin::input;
namespace scenario = wheeltwin::scenario;

namespace {

scenario::RoadSpec read(const std::string& text, scenario::IssueLog& log) {
  const YAML::Node root = YAML::Load(text);
  scenario::MapReader r(root, "", log);
  return scenario::read_road(r);
}

}  // namespace

TEST(RoadMap, PatchesOverlayTheDefaultWithASmoothBorderBlend) {
  scenario::IssueLog log("inline.yaml");
  const auto road = read(R"(road:
  contact: lugre
  theta: 1.0
  transition_m: 0.4
  patches:
    - {name: ice, theta: 5, rect: {x_min_m: 2, x_max_m: 4, y_min_m: -1, y_max_m: 1}}
    - {name: wet, theta: 2, polygon: [[3, -1], [3.5, -1], [3.5, 1], [3, 1]], transition_m: 0}
)",
                         log);
  ASSERT_TRUE(log.empty());
  const wheeltwin::contact::RoadMap map(road);
  EXPECT_WITHIN(map.theta_at(0.0, 0.0), 1.0, absolute(1e-12));
  EXPECT_WITHIN(map.theta_at(2.0, 0.0), 3.0, absolute(1e-12));   // on the border: half way
  EXPECT_WITHIN(map.theta_at(2.25, 0.0), 5.0, absolute(1e-12));  // past half the blend
  EXPECT_WITHIN(map.theta_at(1.75, 0.0), 1.0, absolute(1e-12));
  EXPECT_WITHIN(map.theta_at(2.1, 0.0), 1.0 + 4.0 * (0.75 * 0.75 * (3 - 1.5)), absolute(1e-12));
  EXPECT_WITHIN(map.theta_at(3.2, 0.0), 2.0, absolute(1e-12));  // later patch wins, hard edge
  EXPECT_WITHIN(map.theta_at(3.7, 0.0), 5.0, absolute(1e-12));
  EXPECT_EQ(road.tyre.name, "wheelchair_pneumatic_indoor");
  EXPECT_WITHIN(road.tyre.lugre.longitudinal.sigma0_per_m, 300.0, absolute(0.0));
}

TEST(RoadMap, BadPatchThetaIsReportedWithItsKeyAndRule) {
  scenario::IssueLog log("inline.yaml");
  read(R"(road:
  patches:
    - {theta: -2, rect: {x_min_m: 0, x_max_m: 1, y_min_m: 0, y_max_m: 1}}
)",
       log);
  try {
    log.throw_if_any();
    FAIL() << "no issue recorded";
  } catch (const input::SetupError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("road.patches[0].theta"), std::string::npos) << what;
    EXPECT_NE(what.find("must be in [0.001, 100]"), std::string::npos) << what;
  }
}

TEST(RoadMap, RampsAndObstaclesBecomeGroundGeoms) {
  scenario::RoadSpec road;
  road.ramps.push_back({});
  road.obstacles.push_back({});
  const std::string xml = wheeltwin::contact::road_world_xml(road);
  EXPECT_NE(xml.find("name=\"ramp_0\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"ramp_0_top\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"obstacle_0\""), std::string::npos);
  EXPECT_NE(wheeltwin::contact::road_json(road).find("\"ramps\""), std::string::npos);
}

TEST(RoadMap, TyreScenariosAndParameterSetsLoad) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const char* dir : {"scenarios/lugre", "scenarios/showcase"}) {
    for (const auto& e : fs::directory_iterator(fs::path(WHEELTWIN_SOURCE_ROOT) / dir)) {
      if (e.path().extension() != ".yaml") continue;
      ++files;
      EXPECT_NO_THROW({
        const auto s = scenario::load_scenario(e.path());
        EXPECT_EQ(s.road.contact, scenario::ContactKind::kLugre) << e.path();
      }) << e.path();
    }
  }
  EXPECT_GE(files, 7);
  for (const char* tyre : {"wheelchair_pneumatic_indoor", "canudas_tsiotras_1999", "chrono_hmmwv"})
    EXPECT_NO_THROW(scenario::load_tyre(scenario::tyre_file(tyre))) << tyre;
}
