// The chair's generated visual meshes: every part imports, loads in MuJoCo, and the wheels
// have the model's dimensions.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "wheeltwin/mesh/mesh_import.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::mesh {
namespace {

using wheeltwin::testing::absolute;

TEST(ChairAssets, GeneratedMeshesLoadInMujocoWithTheModelsWheelSizes) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("wheeltwin_chair_assets_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(WHEELTWIN_MAKE_CHAIR_ASSETS) + " --sources '" +
                          (dir / "src").string() + "' --out '" + (dir / "meshes").string() +
                          "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  // every generated obj as a mesh geom of one body
  std::ostringstream assets, geoms;
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "meshes")) {
    if (e.path().extension() != ".obj") continue;
    const std::string name = e.path().stem().string();
    assets << "<mesh name='" << name << "' file='" << e.path().string() << "'/>";
    geoms << "<geom type='mesh' mesh='" << name << "'/>";
    ++count;
  }
  EXPECT_EQ(count, 11);
  std::ofstream(dir / "m.xml") << "<mujoco><asset>" << assets.str()
                               << "</asset><worldbody><body><freejoint/>" << geoms.str()
                               << "</body></worldbody></mujoco>";
  char err[1000] = "";
  mjModel* m = mj_loadXML((dir / "m.xml").c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  EXPECT_EQ(m->nmesh, 11);
  mj_deleteModel(m);

  // drive tyre: radius 0.17 m, width 0.076 m; caster tyre radius 0.10 m
  TriangleMesh tyre;
  std::string error;
  ASSERT_TRUE(read_mesh(dir / "meshes" / "drive_tyre.obj", tyre, error)) << error;
  const Bounds3 b = bounds_of(tyre);
  EXPECT_WITHIN(b.max[0] - b.min[0], 0.34, absolute(0.002));
  EXPECT_WITHIN(b.max[2] - b.min[2], 0.34, absolute(0.002));
  EXPECT_WITHIN(b.max[1] - b.min[1], 0.076, absolute(0.002));
  TriangleMesh caster;
  ASSERT_TRUE(read_mesh(dir / "meshes" / "caster_tyre.obj", caster, error)) << error;
  EXPECT_WITHIN(bounds_of(caster).max[2], 0.10, absolute(0.002));

  // the mjcf snippet names every mesh
  std::ifstream snippet(dir / "meshes" / "chair_visuals.xml");
  const std::string text((std::istreambuf_iterator<char>(snippet)), {});
  EXPECT_NE(text.find("<mesh name=\"drive_tyre\" file=\"meshes/drive_tyre.obj\"/>"),
            std::string::npos);
  EXPECT_NE(text.find("<!-- body wheel_left -->"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wheeltwin::mesh
