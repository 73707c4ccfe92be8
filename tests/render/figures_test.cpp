// Figures: gnuplot writes PNGs and PDFs titled with scenario and law, from scripts with relative
// paths; errors as named, headings in degrees, the road in fig_xy, overlays of runs and grouped
// batch figures; bad input is named.
#include "wheeltwin/render/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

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

// the whole text of a file
std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// true when a file starts with the PDF magic bytes
bool is_pdf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[5] = {};
  in.read(head, 4);
  return std::string(head) == "%PDF";
}

TEST(Figures, RunFiguresArePngAndPdfTitledWithScenarioAndLaw) {
  TempDir tmp("figs");
  std::string error;
  SyntheticRunSpec spec;
  spec.controller = "kanayama";
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", spec, error)) << error;
  const Result r = render_figures(tmp.path / "run");
  ASSERT_TRUE(r.ok) << r.error;
  for (const char* name : {"fig_errors", "fig_speeds_torques", "fig_xy", "fig_slip_loads"}) {
    expect_figure(tmp.path / "run" / (std::string(name) + ".png"));
    EXPECT_TRUE(is_pdf(tmp.path / "run" / (std::string(name) + ".pdf"))) << name;
  }
  const std::string script = text_of(tmp.path / "run" / "figures.gp");
  // four titles name the scenario and the law
  std::size_t titles = 0;
  for (std::size_t at = script.find("synthetic - kanayama"); at != std::string::npos;
       at = script.find("synthetic - kanayama", at + 1))
    ++titles;
  EXPECT_EQ(titles, 4u) << script;
}

TEST(Figures, ScriptUsesRelativePathsAndRerunsInACopiedFolder) {
  TempDir tmp("figrel");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  ASSERT_TRUE(render_figures(tmp.path / "run").ok);
  const std::string script = text_of(tmp.path / "run" / "figures.gp");
  EXPECT_EQ(script.find(tmp.path.string()), std::string::npos) << "an absolute path in the script";
  // the folder moved elsewhere: the script still runs there and writes there
  std::filesystem::copy(tmp.path / "run", tmp.path / "moved");
  for (const auto& f : std::filesystem::directory_iterator(tmp.path / "moved"))
    if (f.path().extension() == ".png" || f.path().extension() == ".pdf")
      std::filesystem::remove(f.path());
  const std::string cmd = "cd '" + (tmp.path / "moved").string() + "' && gnuplot figures.gp";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  expect_figure(tmp.path / "moved" / "fig_xy.png");
}

TEST(Figures, ErrorsArePlottedAsNamedAndHeadingsInDegrees) {
  TempDir tmp("figerr");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  ASSERT_TRUE(render_figures(tmp.path / "run").ok);
  const std::string script = text_of(tmp.path / "run" / "figures.gp");
  // P's error from e_x and e_y; C's error as its own, labelled curve
  EXPECT_NE(script.find("sqrt(column(\"e_x_m\")**2+column(\"e_y_m\")**2)"), std::string::npos);
  EXPECT_NE(script.find("t '|e_P| = |P_r - P|'"), std::string::npos);
  EXPECT_NE(script.find("t '|C_r - C|'"), std::string::npos);
  EXPECT_NE(script.find("heading error [deg]"), std::string::npos);
  EXPECT_EQ(script.find("[rad]"), std::string::npos) << "an axis still in radians";
  EXPECT_EQ(script.find("[rad/s]"), std::string::npos);
}

TEST(Figures, XyFigureDrawsTheRoadWithTheKeyOutside) {
  TempDir tmp("figxy");
  std::string error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "run", SyntheticRunSpec{}, error)) << error;
  ASSERT_TRUE(render_figures(tmp.path / "run").ok);
  const std::string script = text_of(tmp.path / "run" / "figures.gp");
  // the synthetic road: two patches, a ramp and two obstacles, and the base road
  std::size_t polygons = 0;
  for (std::size_t at = script.find(" polygon from "); at != std::string::npos;
       at = script.find(" polygon from ", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, 5u);
  EXPECT_NE(script.find("road theta 1 (base)"), std::string::npos);
  EXPECT_NE(script.find("road theta 2"), std::string::npos);
  EXPECT_NE(script.find("road theta 4"), std::string::npos);
  EXPECT_NE(script.find("'obstacle'"), std::string::npos);
  EXPECT_NE(script.find("'ramp'"), std::string::npos);
  const auto xy = script.find("fig_xy");
  EXPECT_NE(script.find("set key outside", xy), std::string::npos);
}

TEST(Figures, ComparisonOverlaysEveryRun) {
  TempDir tmp("figcmp");
  std::string error;
  SyntheticRunSpec a, b;
  b.offset_y_m = 1.0;
  b.controller = "backstepping";
  ASSERT_TRUE(write_synthetic_run(tmp.path / "a", a, error)) << error;
  ASSERT_TRUE(write_synthetic_run(tmp.path / "b", b, error)) << error;
  const std::vector<std::filesystem::path> dirs = {tmp.path / "a", tmp.path / "b"};
  const Result r = render_comparison_figures(dirs, {"run A", ""}, tmp.path / "cmp");
  ASSERT_TRUE(r.ok) << r.error;
  for (const char* name : {"compare_errors", "compare_xy", "compare_speeds"}) {
    expect_figure(tmp.path / "cmp" / (std::string(name) + ".png"));
    EXPECT_TRUE(is_pdf(tmp.path / "cmp" / (std::string(name) + ".pdf")));
  }
  const std::string script = text_of(tmp.path / "cmp" / "compare.gp");
  EXPECT_NE(script.find("'../a/timeseries.csv'"), std::string::npos);
  EXPECT_NE(script.find("'../b/timeseries.csv'"), std::string::npos);
  EXPECT_NE(script.find("'run A'"), std::string::npos);
  EXPECT_NE(script.find("'synthetic - backstepping'"), std::string::npos);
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
  EXPECT_TRUE(is_pdf(tmp.path / "b.pdf"));
  const Result bad =
      render_batch_figure(tmp.path / "results.csv", "nope", "k_x", tmp.path / "c.png");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("missing column nope"), std::string::npos) << bad.error;
}

TEST(Figures, BatchMetricIsGroupedByTheSecondSweptKeyWithFailedRunsMarked) {
  TempDir tmp("batchgroup");
  {
    // results.csv as a batch writes it: the swept keys between sample and status
    std::ofstream csv(tmp.path / "results.csv");
    csv << "id,file,scenario,point,sample,reference.v_mps,controller.gains.k_x,status,cause,"
           "expectations_met,rms_pos_err_m\n";
    int point = 0;
    for (double v : {0.2, 0.4})
      for (double k : {1.0, 2.0, 3.0}) {
        const bool failed = v == 0.4 && k == 3.0;
        csv << "r" << point << ",s.yaml,s," << point << ",-1," << v << "," << k << ","
            << (failed ? "diverged,\"NaN in qacc, at t = 1 s\",false," : "ok,,true,")
            << (failed ? "nan" : std::to_string(0.01 * k)) << "\n";
        ++point;
      }
  }
  const Result r = render_batch_figure(tmp.path / "results.csv", "rms_pos_err_m", "reference.v_mps",
                                       tmp.path / "m.png");
  ASSERT_TRUE(r.ok) << r.error;
  expect_figure(tmp.path / "m.png");
  const std::string script = text_of(tmp.path / "m.gp");
  EXPECT_NE(script.find("one line per controller.gains.k_x"), std::string::npos);
  for (const char* g :
       {"controller.gains.k_x = 1'", "controller.gains.k_x = 2'", "controller.gains.k_x = 3'"})
    EXPECT_NE(script.find(g), std::string::npos) << g;
  EXPECT_NE(script.find("failed run"), std::string::npos);
  // the mean lines: ok runs only (k_x = 3 has no ok run at 0.4 m/s)
  EXPECT_NE(script.find("$mean0 << EOD\nparameter,mean\n0.2,0.01\n0.4,0.01\nEOD"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("$mean2 << EOD\nparameter,mean\n0.2,0.03\nEOD"), std::string::npos);
  EXPECT_NE(script.find("'rms_pos_err_m [m]'"), std::string::npos);
  EXPECT_NE(script.find("'reference.v_mps [m/s]'"), std::string::npos);
  EXPECT_NE(script.find("set offsets graph"), std::string::npos) << "markers at the ends clip";
  EXPECT_EQ(script.find(tmp.path.string()), std::string::npos) << "an absolute path";
}

TEST(Figures, UnitsComeFromColumnSuffixes) {
  EXPECT_EQ(unit_of_column("rms_pos_err_m"), "m");
  EXPECT_EQ(unit_of_column("reference.v_mps"), "m/s");
  EXPECT_EQ(unit_of_column("peak_torque_Nm"), "N m");
  EXPECT_EQ(unit_of_column("peak_a_long_mps2"), "m/s^2");
  EXPECT_EQ(unit_of_column("control_energy_J"), "J");
  EXPECT_EQ(unit_of_column("controller.gains.k_x"), "-");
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
