#include "wheeltwin/scenario/fault_loader.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace wheeltwin::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// the kinds every sensor target has (PX4's failure injection names them so)
std::vector<FaultKindSpec> sensor_kinds() {
  return {
      {"off", {}},
      {"stuck", {}},
      {"garbage", {{"min", kNaN, -1e6, 1e6, false}, {"max", kNaN, -1e6, 1e6, false}}},
      {"wrong", {{"scale", 1.2, -100.0, 100.0, false}, {"offset", 0.0, -1e4, 1e4, false}}},
      {"slow", {{"rate_hz", 10.0, 0.0, 1000.0, true}}},
      {"delayed", {{"delay_s", 0.1, 0.0, 2.0, true}}},
      {"intermittent", {{"off_probability", 0.5, 0.0, 1.0, false}}},
  };
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

NumberRule param_rule(const FaultParamSpec& p) {
  return [p](double v) -> std::string {
    const bool low = p.min_exclusive ? v > p.min_value : v >= p.min_value;
    if (low && v <= p.max_value) return {};
    std::ostringstream s;
    s << "must be in " << (p.min_exclusive ? "(" : "[") << p.min_value << ", " << p.max_value
      << "]";
    return s.str();
  };
}

const FaultTargetSpec* find_target(const std::string& name) {
  for (const FaultTargetSpec& t : fault_catalog()) {
    if (t.target == name) return &t;
  }
  return nullptr;
}

// cross-parameter rules of one kind, located at the entry
void check_kind_rules(const FaultSpec& f, MapReader& r) {
  if (f.kind == "garbage") {
    const bool lo = f.params.count("min") != 0, hi = f.params.count("max") != 0;
    if (lo != hi) r.missing(lo ? "max" : "min", "give both min and max, or neither");
    if (lo && hi && !(f.params.at("max") > f.params.at("min")))
      r.missing("max", "must be above min");
  }
  if (f.kind == "wrong" && f.params.at("scale") == 1.0 && f.params.at("offset") == 0.0)
    r.missing("scale", "give scale != 1 or offset != 0 (as given the sensor is right)");
}

FaultSpec read_fault(const YAML::Node& n, const std::string& path, IssueLog& log,
                     double duration_s) {
  FaultSpec f;
  MapReader r(n, path, log);
  std::vector<std::string> targets;
  for (const FaultTargetSpec& t : fault_catalog()) targets.push_back(t.target);
  f.target = r.required_string("target", targets);
  const FaultTargetSpec* target = find_target(f.target);
  f.channel = r.string("channel", target ? target->channels.front() : "all",
                       target ? target->channels : std::vector<std::string>{"all"});
  std::vector<std::string> kinds;
  if (target) {
    for (const FaultKindSpec& k : target->kinds) kinds.push_back(k.kind);
  }
  f.kind = r.required_string("kind", kinds);
  f.start_s = r.number("start_s", 0.0, at_least(0.0));
  if (r.has("start_s") && f.start_s >= duration_s) {
    std::ostringstream rule;
    rule << "must be before the end of the run (duration_s = " << duration_s << ")";
    r.log().add(r.node("start_s"), r.child_path("start_s"), rule.str());
  }
  f.duration_s = r.number("duration_s", kInf, greater_than(0.0));

  // the kind's parameters; any other key names the ones the kind takes
  const FaultKindSpec* kind = nullptr;
  if (target) {
    for (const FaultKindSpec& k : target->kinds) {
      if (k.kind == f.kind) kind = &k;
    }
  }
  if (!kind) {
    r.done();
    return f;
  }
  std::set<std::string> known = {"target", "channel", "kind", "start_s", "duration_s"};
  std::vector<std::string> param_names;
  for (const FaultParamSpec& p : kind->params) {
    known.insert(p.name);
    param_names.push_back(p.name);
    if (const auto v = r.optional_number(p.name, param_rule(p))) {
      f.params[p.name] = *v;
    } else if (!std::isnan(p.default_value)) {
      f.params[p.name] = p.default_value;
    }
  }
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (known.count(key)) continue;
      r.node(key);
      log.add_at(kv.first.Mark(), r.child_path(key), "",
                 "unknown key: " + f.target + " fault kind " + f.kind + " takes " +
                     (param_names.empty() ? std::string("no parameters") : join(param_names)));
    }
  }
  check_kind_rules(f, r);
  r.done();
  return f;
}

}  // namespace

const std::vector<FaultTargetSpec>& fault_catalog() {
  static const std::vector<FaultTargetSpec> catalog = {
      {"encoder", {"all", "right", "left"}, sensor_kinds()},
      {"ahrs", {"all", "attitude", "gyro", "accel"}, sensor_kinds()},
      {"range", {"all", "0", "1", "2", "3"}, sensor_kinds()},
      {"temperature", {"all", "right", "left"}, sensor_kinds()},
      {"command",
       {"all"},
       {{"off", {}},
        {"delayed", {{"delay_s", 0.2, 0.0, 2.0, true}}},
        {"garbage", {{"max_v_mps", 3.0, 0.0, 100.0, true}, {"max_w_radps", 3.0, 0.0, 100.0, true}}},
        {"non_finite", {}}}},
      {"estop", {"all"}, {{"pressed", {}}}},
      {"motor", {"all"}, {{"fan_blocked", {{"gain_scale", 10.0, 1.0, 1e4, true}}}}},
  };
  return catalog;
}

std::vector<FaultSpec> read_faults(MapReader& scenario_root, const DeploySpec& deploy,
                                   double duration_s) {
  std::vector<FaultSpec> out;
  if (!scenario_root.has("faults")) {
    scenario_root.node("faults");
    return out;
  }
  const YAML::Node n = scenario_root.node("faults");
  IssueLog& log = scenario_root.log();
  if (n.IsNull()) return out;
  if (!n.IsSequence()) {
    log.add(n, "faults", "must be a list of {target, kind, start_s, duration_s, ...}");
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(read_fault(n[i], "faults[" + std::to_string(i) + "]", log, duration_s));
  if (!out.empty() && !deploy.deployed()) {
    log.add_at(n.Mark(), "faults", "<sequence>",
               std::string("faults act between the twin and the chair runtime: they need "
                           "deploy.mode sil or hil (deploy.mode is ") +
                   input::to_string(deploy.mode) + ")");
  }
  return out;
}

}  // namespace wheeltwin::scenario
