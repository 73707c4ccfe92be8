// Figures: gnuplot writes the PNGs with the expected size; bad input is named.
#include "wheeltwin/render/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "render_test_support.hpp"
#include "wheeltwin/render/synthetic_run.hpp"

namespace wheeltwin::render {
namespace {

using test_support::TempDir;

void expect_figure(const std::filesystem::path& png) {
  int w = 0, h = 0;
  ASSERT_TRUE(test_support::png_size(png, w, h)) << png << " is not a PNG";
  EXPECT_EQ(w, kFigureWidth_px) << png;
  EXPECT_EQ(h, kFigureHeight_px) << png;
}

TEST(Figures, RunFiguresExistWithTheExpectedSize) {
  TempDir tmp("figs");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  const Result r = render_figures(tmp.path / "run");
  ASSERT_TRUE(r.ok) << r.error;
  for (const char* name :
       {"fig_errors.png", "fig_speeds_torques.png", "fig_xy.png", "fig_slip_loads.png"})
    expect_figure(tmp.path / "run" / name);
  EXPECT_TRUE(std::filesystem::exists(tmp.path / "run" / "figures.gp"));
}

TEST(Figures, MissingColumnIsNamed) {
  TempDir tmp("figcol");
  std::filesystem::create_directories(tmp.path / "run");
  std::ofstream(tmp.path / "run" / "timeseries.csv") << "t_s,x_m\n0,0\n1,1\n";
  const Result r = render_figures(tmp.path / "run");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("missing column y_m"), std::string::npos) << r.error;
}

TEST(Figures, BatchMetricAgainstParameter) {
  TempDir tmp("batch");
  {
    std::ofstream csv(tmp.path / "results.csv");
    csv << "run,k_x,rms_pos_err_m\n";
    for (int i = 0; i < 12; ++i)
      csv << i << "," << 0.5 * (i % 6) << "," << 1.0 / (1 + i % 6) << "\n";
  }
  const Result r =
      render_batch_figure(tmp.path / "results.csv", "rms_pos_err_m", "k_x", tmp.path / "b.png");
  ASSERT_TRUE(r.ok) << r.error;
  expect_figure(tmp.path / "b.png");
  const Result bad =
      render_batch_figure(tmp.path / "results.csv", "nope", "k_x", tmp.path / "c.png");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("missing column nope"), std::string::npos) << bad.error;
}

TEST(Figures, PlannerPathSpeedCurvature) {
  TempDir tmp("plan");
  {
    std::ofstream csv(tmp.path / "plan.csv");
    csv << "t_s,s_m,x_m,y_m,heading_rad,v_mps,w_radps,curvature_1pm,a_long_mps2,a_lat_mps2,"
           "jerk_mps3\n";
    for (int i = 0; i <= 100; ++i) {
      const double s = 0.05 * i;
      csv << 0.1 * i << "," << s << "," << 2 * std::sin(s / 2) << "," << 2 * (1 - std::cos(s / 2))
          << "," << s / 2 << ",0.5,0.25,0.5,0,0.125,0\n";
    }
  }
  const Result r = render_plan_figure(tmp.path / "plan.csv", tmp.path / "plan.png");
  ASSERT_TRUE(r.ok) << r.error;
  expect_figure(tmp.path / "plan.png");
}

TEST(Figures, MissingGnuplotIsAClearError) {
  TempDir tmp("nognu");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  const Result r = render_figures(tmp.path / "run", "/nonexistent/gnuplot");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("not found"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace wheeltwin::render
