// Shared helpers of the deploy tests: a short dissertation-like scenario (a jerk-limited
// straight on the LuGre road) in any deploy mode, and comparisons of logged runs.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::deploy::testing {

/// A 1.2 m straight at up to 0.5 m/s (limits inside the runtime's 1 m/s^2), on the LuGre
/// road, through deploy mode `mode`, lasting duration_s.
inline scenario::Scenario straight_scenario(const std::string& mode, double duration_s = 4.0,
                                            const std::string& extra = "") {
  const std::string text =
      "name: deploy-straight\n"
      "duration_s: " +
      std::to_string(duration_s) +
      "\n"
      "initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
      "reference: {type: straight, distance_m: 1.2, limits: {v_max_mps: "
      "0.5, a_long_max_mps2: 0.8, jerk_max_mps3: 2.0}}\n"
      "controller: {type: kanayama, state_source: estimated}\n"
      "road: {contact: lugre, theta: 1.0}\n"
      "deploy: {mode: " +
      mode + "}\n" + extra;
  return scenario::parse_scenario(text, "deploy_straight.yaml",
                                  std::filesystem::path(WHEELTWIN_SOURCE_DIR) / "scenarios");
}

/// Largest |a - b| of a per-row quantity over the rows both runs logged at equal times.
template <typename Get>
double max_difference(const run::RunResult& a, const run::RunResult& b, Get get) {
  const auto& ra = a.recorder.rows();
  const auto& rb = b.recorder.rows();
  const std::size_t n = std::min(ra.size(), rb.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_DOUBLE_EQ(ra[i].t_s, rb[i].t_s);
    worst = std::max(worst, std::abs(get(ra[i]) - get(rb[i])));
  }
  return worst;
}

/// Largest value of a per-row quantity from t >= from_s.
template <typename Get>
double max_from(const run::RunResult& r, double from_s, Get get) {
  double worst = 0.0;
  for (const run::Row& row : r.recorder.rows()) {
    if (row.t_s >= from_s) worst = std::max(worst, std::abs(get(row)));
  }
  return worst;
}

}  // namespace wheeltwin::deploy::testing
