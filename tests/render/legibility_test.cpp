// Legibility of videos: nice inset ticks, one continuous road colour scale, the HUD's rows
// and titles, and rendered colours that match the legend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "hud.hpp"
#include "render_test_support.hpp"
#include "scene_decor.hpp"
#include "wheeltwin/render/frame_renderer.hpp"
#include "wheeltwin/render/nice_axis.hpp"
#include "wheeltwin/render/synthetic_run.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::render {
namespace {

using test_support::TempDir;
using wheeltwin::testing::absolute;

// the mantissa of a step: 1, 2 or 5 for a 1-2-5 axis
double mantissa(double step) {
  return step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
}

// relative luminance of a colour (sRGB weights, no gamma: enough to order colours)
double lightness(const Rgba& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

TEST(NiceAxis, TicksFollowTheOneTwoFiveRuleAndCoverTheData) {
  const double cases[][2] = {{0, 0.0043}, {0, 0.028},  {-3.7, 12.2}, {0, 0.42},
                             {-0.9, 0.1}, {0.0, 17.0}, {2.0, 2.0},   {-40, 35}};
  for (const auto& c : cases) {
    const NiceAxis a = nice_axis(c[0], c[1], 6, 1e-3);
    const double m = mantissa(a.step);
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9)
        << "step " << a.step << " for [" << c[0] << ", " << c[1] << "]";
    EXPECT_LE(a.lo, c[0] + 1e-12);
    EXPECT_GE(a.hi, c[1] - 1e-12);
    EXPECT_LE(a.count, 6);
    EXPECT_GE(a.count, 2);
    EXPECT_WITHIN(a.hi, a.lo + (a.count - 1) * a.step, absolute(1e-9 * (1 + std::abs(a.hi))));
  }
}

TEST(NiceAxis, MillimetreErrorsAtOneSecondGetDistinctLabels) {
  // the bug: an inset auto-ranged over errors of a few millimetres printed "0" five times
  const NiceAxis a = nice_axis(0.0, 0.0031, 5, 0.001);
  const auto labels = a.labels();
  const std::set<std::string> distinct(labels.begin(), labels.end());
  EXPECT_EQ(distinct.size(), labels.size()) << "repeated tick labels";
  EXPECT_EQ(labels.front(), "0.000");
  EXPECT_EQ(labels.back(), "0.004");
  // a span below the minimum is widened to it, with ticks still readable
  const auto flat = nice_axis(0.0, 0.0, 5, 0.01).labels();
  EXPECT_EQ(std::set<std::string>(flat.begin(), flat.end()).size(), flat.size());
}

TEST(RoadColours, OneContinuousScaleDarkeningWithTheta) {
  // lightness falls steadily from theta 1 to 8; no jumps; nothing near white above theta 1
  double previous = lightness(theta_colour(1.0));
  for (double theta = 1.01; theta <= 8.0; theta += 0.01) {
    const Rgba c = theta_colour(theta);
    const double l = lightness(c);
    EXPECT_LT(l, previous + 1e-9) << "lightness rises at theta " << theta;
    EXPECT_LT(previous - l, 0.01) << "a jump at theta " << theta;
    previous = l;
  }
  // the cases: 1.5 between dry and wet (not ice-white), 2 a clear blue, >= 4 dark
  const double dry = lightness(theta_colour(1.0)), wet = lightness(theta_colour(2.0));
  EXPECT_LT(lightness(theta_colour(1.5)), dry);
  EXPECT_GT(lightness(theta_colour(1.5)), wet);
  EXPECT_GT(theta_colour(2.0)[2], theta_colour(2.0)[0] + 0.2) << "theta 2 is not blue";
  EXPECT_LT(lightness(theta_colour(4.0)), 0.6);
  EXPECT_LT(lightness(theta_colour(10.0)), 0.25);
  EXPECT_EQ(theta_colour(0.5), theta_colour(1.0));
}

TEST(RoadColours, TheLegendListsTheValuesTheRoadHolds) {
  std::vector<RoadPatch> patches(3);
  patches[0].theta = 5.0;
  patches[1].theta = 2.0;
  patches[2].theta = 5.0;
  EXPECT_EQ(road_theta_values(2.0, patches), (std::vector<double>{2.0, 5.0}));
  EXPECT_EQ(road_theta_values(1.0, {}), (std::vector<double>{1.0}));
}

TEST(Hud, KeepsTheLawRowAndGivesTheOverlayTableColumnHeaders) {
  HudSample s;
  s.law = "kanayama";
  s.e_th_rad = 0.1;
  const auto blocks = hud_blocks(s);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].titles.substr(0, 8), "time\nlaw");
  EXPECT_NE(blocks[0].values.find("\nkanayama\n"), std::string::npos) << blocks[0].values;
  EXPECT_NE(blocks[1].values.find("5.7 deg"), std::string::npos) << blocks[1].values;

  const auto cols = overlay_hud_columns({"run A", "run B"}, {s, s});
  ASSERT_EQ(cols.size(), 5u);
  const char* headers[] = {"run", "law", "position error", "heading error", "speed"};
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(cols[c].substr(0, cols[c].find('\n')), headers[c]);
    EXPECT_EQ(std::count(cols[c].begin(), cols[c].end(), '\n'), 2) << "a header and two rows";
  }
  EXPECT_NE(cols[0].find("run B"), std::string::npos);
}

// one synthetic run written to dir/run and loaded back
std::vector<RunRecord> one_run(const TempDir& dir, const SyntheticRunSpec& spec) {
  std::string error;
  std::vector<RunRecord> runs(1);
  EXPECT_TRUE(write_synthetic_run(dir.path / "run", spec, error)) << error;
  EXPECT_TRUE(load_run(dir.path / "run", runs[0], error)) << error;
  return runs;
}

// options of a 640 x 480 frame
RenderOptions frame_640x480() {
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  return options;
}

TEST(FrameRenderer, LabelSetsThePaneTitleAndTheLawStaysInTheHud) {
  TempDir tmp("label");
  SyntheticRunSpec spec;
  spec.controller = "kanayama";
  const std::vector<RunRecord> runs = one_run(tmp, spec);
  ASSERT_FALSE(::testing::Test::HasFailure());
  std::string error;
  RenderOptions options = frame_640x480();
  options.labels = {"my pane"};
  FrameRenderer renderer;
  ASSERT_TRUE(renderer.init(runs, options, error)) << error;
  EXPECT_EQ(renderer.title(0), "my pane");
  EXPECT_EQ(renderer.hud_sample(0, 1.0).law, "kanayama");
}

TEST(FrameRenderer, TopViewKeepsTheChairInsideTheSceneAreaAtEveryFrame) {
  TempDir tmp("framed");
  std::string error;
  SyntheticRunSpec a, b;
  b.offset_y_m = 1.5;
  b.radius_m = 2.5;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "a", a, error)) << error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "b", b, error)) << error;
  std::vector<RunRecord> runs(2);
  ASSERT_TRUE(load_run(tmp.path / "a", runs[0], error)) << error;
  ASSERT_TRUE(load_run(tmp.path / "b", runs[1], error)) << error;
  for (Layout layout : {Layout::side_by_side, Layout::overlay}) {
    RenderOptions options;
    options.layout = layout;
    FrameRenderer renderer;
    ASSERT_TRUE(renderer.init(runs, options, error)) << error;
    const int tiles = layout == Layout::overlay ? 1 : 2;
    for (int t = 0; t < tiles; ++t) {
      const TileLayout l = renderer.layout(t);
      const TopView v = renderer.top_view(t);
      EXPECT_EQ(l.scene.bottom, l.insets.bottom + l.insets.height);
      EXPECT_EQ(l.hud.bottom, l.scene.bottom + l.scene.height);
      for (int k = 0; k < renderer.frame_count(); ++k) {
        const double time = renderer.frame_time_s(k);
        for (const SyntheticRunSpec* s : {&a, &b}) {
          // the chassis box's corners (and the wheels' reach) at the pose of this frame
          const double th = s->speed_mps / s->radius_m * time;
          const double px = s->radius_m * std::sin(th);
          const double py = s->radius_m * (1.0 - std::cos(th)) + s->offset_y_m;
          for (int c = 0; c < 8; ++c) {
            const double lx = kSyntheticBoxCentre_m[0] + (c & 1 ? 1 : -1) * kSyntheticBoxHalf_m[0];
            const double ly = (c & 2 ? 1 : -1) * 0.37;  // the wheels' outer faces
            const double z = c & 4 ? kSyntheticAxleHeight_m + 0.28 : 0.0;
            double u = 0, w = 0;
            ASSERT_TRUE(project_top(v, px + std::cos(th) * lx - std::sin(th) * ly,
                                    py + std::sin(th) * lx + std::cos(th) * ly, z, u, w));
            EXPECT_TRUE(l.scene.contains(u, w))
                << "tile " << t << " t = " << time << ": corner at (" << u << ", " << w << ")";
          }
        }
      }
    }
  }
}

TEST(FrameRenderer, ChaseCameraKeepsTheChairInTheMiddleOfTheSceneArea) {
  TempDir tmp("chase");
  SyntheticRunSpec spec;
  spec.road = false;
  const std::vector<RunRecord> runs = one_run(tmp, spec);
  ASSERT_FALSE(::testing::Test::HasFailure());
  std::string error;
  RenderOptions options = frame_640x480();
  options.camera = CameraMode::chase;
  FrameRenderer renderer;
  ASSERT_TRUE(renderer.init(runs, options, error)) << error;
  const PixelRect scene = renderer.layout(0).scene;
  for (double t : {0.0, 1.5, 3.0}) {
    const auto frame = renderer.render(t);
    const auto blob = test_support::green_blob(frame, 640, 480);
    ASSERT_GT(blob.count, 200) << "no chair at t = " << t;
    // the chassis straddles the vertical centre line of the scene area, inside the area
    EXPECT_WITHIN(blob.x + 0.5, scene.left + 0.5 * scene.width, absolute(0.1 * scene.width))
        << "t = " << t;
    EXPECT_TRUE(scene.contains(blob.x, blob.y)) << "t = " << t;
  }
}

TEST(FrameRenderer, RoadAndFloorShowTheLegendColoursOfTheirTheta) {
  TempDir tmp("colours");
  const std::vector<RunRecord> runs = one_run(tmp, SyntheticRunSpec{});
  ASSERT_FALSE(::testing::Test::HasFailure());
  std::string error;
  RenderOptions options = frame_640x480();
  options.hud = false;
  FrameRenderer renderer;
  ASSERT_TRUE(renderer.init(runs, options, error)) << error;
  const auto frame = renderer.render(0.0);
  const auto pixel = [&](double x, double y, double z) {
    double u = 0, w = 0;
    project_top(renderer.top_view(0), x, y, z, u, w);
    return frame.data() + 4 * (static_cast<std::size_t>(w) * 640 + static_cast<std::size_t>(u));
  };
  // the wet rectangle (theta 2), the icy pentagon (theta 4), the base road (theta 1)
  const struct {
    double x, y, theta;
  } spots[] = {{1.75, 0.25, 2.0}, {-0.8, 2.0, 4.0}, {-1.0, -0.9, 1.0}};
  for (const auto& s : spots) {
    const std::uint8_t* p = pixel(s.x, s.y, 0.003);
    const Rgba c = theta_colour(s.theta);
    for (int k = 0; k < 3; ++k)
      EXPECT_WITHIN(p[k] / 255.0, c[k], absolute(0.08))
          << "channel " << k << " at theta " << s.theta << " (" << s.x << ", " << s.y << ")";
  }
}

}  // namespace
}  // namespace wheeltwin::render
