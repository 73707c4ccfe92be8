// The one rule for numbers: every scalar of a scenario is finite and within a physical range,
// a reference whose values are not finite (or faster than the chair) is an error at its key,
// the work of a run is bounded, and an expectation window lies inside the run.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "malformed_case.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace {

namespace fs = std::filesystem;
namespace input = wheeltwin::input;
namespace scenario = wheeltwin::scenario;

// a valid scenario with a replaceable reference (line 4) and tail (line 5 on)
std::string scenario_with(const std::string& reference, const std::string& tail = "") {
  return "name: n\n"                                         // 1
         "duration_s: 3\n"                                   // 2
         "initial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"  // 3
         "reference: " +
         reference + "\n" + tail;  // 4, 5...
}

// the first issue of text, which must be rejected
input::Issue first_issue(const std::string& text) {
  try {
    scenario::parse_scenario(text, "case.yaml", fs::current_path());
  } catch (const input::SetupError& e) {
    return e.issues().front();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return {};
}

using Case = wheeltwin::testing::MalformedCase;

class OutOfRangeNumber : public ::testing::TestWithParam<Case> {};

TEST_P(OutOfRangeNumber, IsRejectedAtItsKeyWithTheRule) {
  wheeltwin::testing::expect_rejected(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Rules, OutOfRangeNumber,
    ::testing::Values(
        Case{"lissajous rate -1e308",
             scenario_with("{type: lissajous, A_m: 3, a_radps: 0.39, B_m: 3, b_radps: -1e308}"), 4,
             "reference.b_radps", "must be in"},
        Case{"lissajous amplitude 1e308",
             scenario_with("{type: lissajous, A_m: 1e308, a_radps: 0.39, B_m: 3, b_radps: 0.3}"), 4,
             "reference.A_m", "must be in"},
        Case{"lissajous faster than the chair",
             scenario_with("{type: lissajous, A_m: 1000, a_radps: 1, B_m: 3, b_radps: 0.3}"), 4,
             "reference", "exceeds the 3 m/s speed limit"},
        Case{"circle phase 1e308",
             scenario_with("{type: circle, radius_m: 2, v_mps: 0.5, phase_deg: 1e308}"), 4,
             "reference.phase_deg", "must be in"},
        Case{"circle radius 1e308", scenario_with("{type: circle, radius_m: 1e308, v_mps: 0.5}"), 4,
             "reference.radius_m", "must be in"},
        Case{"initial pose far away",
             "name: n\nduration_s: 3\ninitial_pose: {x_m: 1e300, y_m: 0, heading_deg: 0}\n"
             "reference: {type: hold, pose: {x_m: 0, y_m: 0, heading_deg: 0}}\n",
             3, "initial_pose.x_m", "must be in"},
        Case{"straight of 1e6 m", scenario_with("{type: straight, distance_m: 1e6}"), 4,
             "reference.distance_m", "must be in"},
        Case{"bezier spanning 4e6 m",
             scenario_with("{type: bezier, control_points: [[0, 0], [1e5, 0], [-1e5, 0], [1e5, "
                           "1e5], [-1e5, -1e5], [1e5, 0], [-1e5, 1e5], [1e5, -1e5], [-1e5, 0], "
                           "[1e5, 1e5], [-1e5, -1e5], [1e5, 0], [-1e5, 1e5]]}"),
             4, "reference", "spans more than 20000 m"},
        Case{"expectation window after the end",
             scenario_with("{type: constant, v_mps: 0.5}",
                           "expect: {from_s: 6, position_error_below_m: 0.1}\n"),
             5, "expect.from_s", "inside the run"},
        Case{"10 kHz log over 3600 s",
             "name: n\nduration_s: 3600\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"
             "reference: {type: constant, v_mps: 0.1}\n"
             "physics: {timestep_s: 0.0001}\nlog: {rate_hz: 10000}\n",
             6, "log.rate_hz", "rows: at most"},
        Case{"1e-5 s steps over 3600 s",
             "name: n\nduration_s: 3600\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"
             "reference: {type: constant, v_mps: 0.1}\n"
             "physics: {timestep_s: 0.00001}\ncontroller: {rate_hz: 1000}\n",
             5, "physics.timestep_s", "physics steps: at most"},
        Case{"polygon vertex .nan",
             scenario_with("{type: constant, v_mps: 0.5}",
                           "road:\n  patches:\n    - {theta: 0.5, polygon: [[0, 0], [.nan, 0], "
                           "[1, 1]]}\n"),
             7, "road.patches[0].polygon[1]", "two numbers in"},
        Case{"polygon vertex .inf",
             scenario_with("{type: constant, v_mps: 0.5}",
                           "road:\n  patches:\n    - {theta: 0.5, polygon: [[0, 0], [1, .inf], "
                           "[1, 1]]}\n"),
             7, "road.patches[0].polygon[1]", "two numbers in"},
        Case{"uphill heading 1e308",
             scenario_with("{type: constant, v_mps: 0.5}",
                           "road:\n  slope: {angle_deg: 2, uphill_heading_deg: 1e308}\n"),
             6, "road.slope.uphill_heading_deg", "must be in"},
        Case{"NUL in a patch name (escaped)",
             scenario_with("{type: constant, v_mps: 0.5}",
                           "road:\n  patches:\n    - {name: \"a\\0b\", theta: 0.5, rect: {x_min_m: "
                           "0, x_max_m: 1, y_min_m: 0, y_max_m: 1}}\n"),
             7, "road.patches[0].name", "printable text"},
        Case{"missing tyre file at road.tyre",
             scenario_with("{type: constant, v_mps: 0.5}",
                           "road:\n  contact: lugre\n  tyre: no_such_tyre_file\n"),
             7, "road.tyre", "no such file"}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string n = p.param.what;
      for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

TEST(NumberRules, LongReferencesAreRejectedWithinASecond) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const char* ref : {"{type: straight, distance_m: 1e9}",
                          "{type: path, waypoints: [{x_m: 1, y_m: 0, heading_deg: 0}, {x_m: 2, "
                          "y_m: -1e5, heading_deg: 0}]}"}) {
    EXPECT_NE(first_issue(scenario_with(ref)).rule, "") << ref;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

TEST(NumberRules, BundledLissajousAndCircleStayValid) {
  EXPECT_NO_THROW(scenario::parse_scenario(
      scenario_with("{type: lissajous, A_m: 3, a_radps: 0.39269908169872414, p_rad: "
                    "1.5707963267948966, B_m: 3, b_radps: 0.3141592653589793}"),
      "ok.yaml", fs::current_path()));
  EXPECT_NO_THROW(scenario::parse_scenario(
      scenario_with("{type: circle, radius_m: 2, v_mps: 0.5, phase_deg: 90}",
                    "expect: {from_s: 2.5, position_error_below_m: 1}\n"),
      "ok.yaml", fs::current_path()));
}

}  // namespace
