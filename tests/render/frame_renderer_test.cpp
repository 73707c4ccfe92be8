// A rendered top view shows the chair where the simulation put it.
#include "wheeltwin/render/frame_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "render_test_support.hpp"
#include "wheeltwin/render/synthetic_run.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::render {
namespace {

using wheeltwin::render::test_support::green_blob;
using wheeltwin::render::test_support::TempDir;
using wheeltwin::testing::absolute;

constexpr double kPi = 3.14159265358979323846;

// pixel of a world point (x, y, z) in a top view, rows bottom first, pixel centres at +0.5
void project(const TopView& v, int width, int height, double x, double y, double z, double& u,
             double& w) {
  const double f = 0.5 * height / ((v.distance_m - z) * std::tan(0.5 * v.fovy_deg * kPi / 180.0));
  u = 0.5 * width + (x - v.lookat_x_m) * f - 0.5;
  w = 0.5 * height + (y - v.lookat_y_m) * f - 0.5;
}

// centre of the top face of the synthetic chassis box at time t, from the spec's circle
void box_top_at(const SyntheticRunSpec& s, double t, double& x, double& y, double& z) {
  const double th = s.speed_mps / s.radius_m * t;
  const double px = s.radius_m * std::sin(th);
  const double py = s.radius_m * (1.0 - std::cos(th)) + s.offset_y_m;
  x = px + std::cos(th) * kSyntheticBoxCentre_m[0];
  y = py + std::sin(th) * kSyntheticBoxCentre_m[0];
  z = kSyntheticAxleHeight_m + kSyntheticBoxCentre_m[2] + kSyntheticBoxHalf_m[2];
}

// two synthetic runs written to dir/a and dir/b and loaded back
std::vector<RunRecord> two_runs(const std::filesystem::path& dir, const SyntheticRunSpec& a,
                                const SyntheticRunSpec& b) {
  std::string error;
  std::vector<RunRecord> runs(2);
  EXPECT_TRUE(write_synthetic_run(dir / "a", a, error)) << error;
  EXPECT_TRUE(write_synthetic_run(dir / "b", b, error)) << error;
  EXPECT_TRUE(load_run(dir / "a", runs[0], error)) << error;
  EXPECT_TRUE(load_run(dir / "b", runs[1], error)) << error;
  return runs;
}

TEST(FrameRenderer, TopViewShowsTheChairWhereTheReplayPutsIt) {
  TempDir tmp("frame");
  SyntheticRunSpec spec;
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", spec, error)) << error;
  std::vector<RunRecord> runs(1);
  ASSERT_TRUE(load_run(tmp.path / "run", runs[0], error)) << error;

  RenderOptions options;
  options.width = 640;
  options.height = 480;
  options.hud = false;
  FrameRenderer renderer;
  ASSERT_TRUE(renderer.init(runs, options, error)) << error;
  const TopView view = renderer.top_view(0);

  for (double t : {0.0, 3.0}) {
    const auto frame = renderer.render(t);
    ASSERT_EQ(frame.size(), std::size_t{640 * 480 * 4});
    // not blank: many distinct grey levels
    int lo = 255, hi = 0;
    for (std::size_t i = 0; i < frame.size(); i += 4) {
      lo = std::min<int>(lo, frame[i + 1]);
      hi = std::max<int>(hi, frame[i + 1]);
    }
    EXPECT_GT(hi - lo, 100) << "frame at t = " << t << " looks blank";

    // the green chassis top is where the projection of the replayed pose says
    double x, y, z, u, w;
    box_top_at(spec, t, x, y, z);
    project(view, 640, 480, x, y, z, u, w);
    const auto blob = green_blob(frame, 640, 480);
    const double f =
        0.5 * 480 / ((view.distance_m - z) * std::tan(0.5 * view.fovy_deg * kPi / 180));
    const double area_px = 4 * kSyntheticBoxHalf_m[0] * kSyntheticBoxHalf_m[1] * f * f;
    EXPECT_WITHIN(blob.count, area_px, wheeltwin::testing::relative(0.35));
    EXPECT_WITHIN(blob.x, u, absolute(2.5));
    EXPECT_WITHIN(blob.y, w, absolute(2.5));
  }

  // the wet patch (theta 2) shows blue at its projected centre
  const auto frame = renderer.render(0.0);
  double u, w;
  project(view, 640, 480, 1.75, 0.25, 0.003, u, w);
  const std::uint8_t* p = frame.data() + 4 * (static_cast<std::size_t>(std::lround(w)) * 640 +
                                              static_cast<std::size_t>(std::lround(u)));
  EXPECT_GT(p[2], p[0] + 60) << "wet patch not blue: rgb " << int(p[0]) << " " << int(p[1]) << " "
                             << int(p[2]);
}

TEST(FrameRenderer, SideBySideTilesEachShowTheirRun) {
  TempDir tmp("tiles");
  SyntheticRunSpec a;
  SyntheticRunSpec b;
  b.offset_y_m = 1.0;
  std::vector<RunRecord> runs = two_runs(tmp.path, a, b);
  ASSERT_FALSE(::testing::Test::HasFailure());
  std::string error;

  RenderOptions options;
  options.width = 640;
  options.height = 240;
  options.hud = false;
  FrameRenderer renderer;
  ASSERT_TRUE(renderer.init(runs, options, error)) << error;
  const auto frame = renderer.render(1.0);

  // each half holds one chassis, the second one 1 m higher in y
  double x, y, z, u, w;
  box_top_at(a, 1.0, x, y, z);
  project(renderer.top_view(0), 320, 240, x, y, z, u, w);
  const auto left = green_blob(frame, 640, 240, 0, 320);
  EXPECT_WITHIN(left.x, u, absolute(2.5));
  EXPECT_WITHIN(left.y, w, absolute(2.5));
  box_top_at(b, 1.0, x, y, z);
  project(renderer.top_view(1), 320, 240, x, y, z, u, w);
  const auto right = green_blob(frame, 640, 240, 320, 640);
  EXPECT_WITHIN(right.x - 320, u, absolute(2.5));
  EXPECT_WITHIN(right.y, w, absolute(2.5));
}

TEST(FrameRenderer, OverlayDrawsEveryRunInOneScene) {
  TempDir tmp("overlay");
  SyntheticRunSpec a;
  SyntheticRunSpec b;
  b.offset_y_m = 1.5;
  std::vector<RunRecord> runs = two_runs(tmp.path, a, b);
  ASSERT_FALSE(::testing::Test::HasFailure());
  std::string error;
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.layout = Layout::overlay;
  options.hud = false;
  FrameRenderer renderer;
  ASSERT_TRUE(renderer.init(runs, options, error)) << error;
  const auto frame = renderer.render(0.0);

  // both chassis show at their projected pixels (green, the second tinted towards its run
  // colour, sky blue)
  for (const SyntheticRunSpec* spec : {&a, &b}) {
    double x, y, z, u, w;
    box_top_at(*spec, 0.0, x, y, z);
    project(renderer.top_view(0), 320, 240, x, y, z, u, w);
    const std::uint8_t* p = frame.data() + 4 * (static_cast<std::size_t>(std::lround(w)) * 320 +
                                                static_cast<std::size_t>(std::lround(u)));
    EXPECT_GT(p[1], p[0] + 40) << "no chair at (" << u << ", " << w << ")";
    if (spec == &a) {
      EXPECT_GT(p[1], p[2] + 40) << "no chair at (" << u << ", " << w << ")";
    } else {
      EXPECT_GT(p[2], p[0] + 40) << "second chair not tinted at (" << u << ", " << w << ")";
    }
  }
}

TEST(FrameRenderer, PrettyChaseAndFixedCamerasRender) {
  TempDir tmp("cams");
  std::string error;
  SyntheticRunSpec spec;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", spec, error)) << error;
  std::vector<RunRecord> runs(1);
  ASSERT_TRUE(load_run(tmp.path / "run", runs[0], error)) << error;
  for (CameraMode cam : {CameraMode::chase, CameraMode::fixed}) {
    RenderOptions options;
    // with the HUD strips, a frame of 640 x 480 leaves a scene area of about 640 x 230
    options.width = 640;
    options.height = 480;
    options.camera = cam;
    options.quality = Quality::pretty;
    FrameRenderer renderer;
    ASSERT_TRUE(renderer.init(runs, options, error)) << error;
    const auto frame = renderer.render(2.0);
    const auto blob = green_blob(frame, 640, 480);
    EXPECT_GT(blob.count, 100) << "chair not visible from camera " << static_cast<int>(cam);
  }
}

TEST(FrameRenderer, RejectsOddSizesAndReplayOfAnotherModel) {
  TempDir tmp("bad");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  std::vector<RunRecord> runs(1);
  ASSERT_TRUE(load_run(tmp.path / "run", runs[0], error)) << error;
  RenderOptions odd;
  odd.width = 321;
  FrameRenderer a;
  EXPECT_FALSE(a.init(runs, odd, error));
  EXPECT_NE(error.find("even"), std::string::npos) << error;

  // a model with a different nq than the replay's columns
  const auto other = tmp.path / "other.xml";
  std::ofstream(other) << "<mujoco><worldbody><body><freejoint name='root'/>"
                          "<geom type='sphere' size='0.1'/></body></worldbody></mujoco>";
  ASSERT_TRUE(load_run(tmp.path / "run", runs[0], error, other)) << error;
  FrameRenderer b;
  EXPECT_FALSE(b.init(runs, RenderOptions{}, error));
  EXPECT_NE(error.find("nq = 7"), std::string::npos) << error;
}

TEST(RunRecord, MissingColumnIsNamed) {
  TempDir tmp("cols");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  std::ofstream(tmp.path / "run" / "timeseries.csv") << "t_s,x_m\n0,0\n";
  RunRecord r;
  EXPECT_FALSE(load_run(tmp.path / "run", r, error));
  EXPECT_NE(error.find("missing column ref_x_m"), std::string::npos) << error;
}

}  // namespace
}  // namespace wheeltwin::render
