#include "wheeltwin/scenario/run_bounds.hpp"

#include <cstdio>

namespace wheeltwin::scenario {
namespace {

// the node of block.key when given, else of duration_s, else the document
YAML::Node where(const YAML::Node& root, const char* block, const char* key) {
  const YAML::Node b = root[block];
  if (b.IsMap() && b[key].IsDefined()) return b[key];
  if (root["duration_s"].IsDefined()) return root["duration_s"];
  return root;
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void check_run_bounds(const Scenario& s, const YAML::Node& root, IssueLog& log) {
  if (!root.IsMap()) return;
  const double steps = s.duration_s / s.physics.timestep_s;
  if (steps > kMaxPhysicsSteps) {
    log.add(where(root, "physics", "timestep_s"), "physics.timestep_s",
            "duration_s / physics.timestep_s = " + g(steps) + " physics steps: at most " +
                g(kMaxPhysicsSteps) + " per run");
  }
  const double rows = s.duration_s * s.log.rate_hz;
  if (rows > kMaxLogRows) {
    log.add(
        where(root, "log", "rate_hz"), "log.rate_hz",
        "log.rate_hz * duration_s = " + g(rows) + " rows: at most " + g(kMaxLogRows) + " per run");
  }
  // a window that starts at or after the end holds no sample: its checks would pass vacuously
  if (s.expect.from_s >= s.duration_s) {
    const YAML::Node x = root["expect"];
    const YAML::Node at = x.IsMap() && x["from_s"].IsDefined() ? x["from_s"] : where(root, "", "");
    log.add(at, "expect.from_s",
            "must be below duration_s = " + g(s.duration_s) +
                " s: the expectation window must lie inside the run");
  }
}

}  // namespace wheeltwin::scenario
