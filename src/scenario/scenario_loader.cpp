#include "wheeltwin/scenario/scenario_loader.hpp"

#include <sodium.h>

#include <cstdlib>

#include "reference_loader.hpp"
#include "sensors_loader.hpp"
#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/scenario/fault_loader.hpp"
#include "wheeltwin/scenario/road_loader.hpp"
#include "wheeltwin/scenario/run_bounds.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {
namespace {

namespace fs = std::filesystem;
namespace control = wheeltwin::control;

std::string sha256_hex(const std::string& bytes) {
  unsigned char out[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(out, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char c : out) {
    s += hex[c >> 4];
    s += hex[c & 15];
  }
  return s;
}

// controller.traction: the stage's switches and numbers, each in the range the stage checks
control::TractionConfig read_traction(MapReader& ctl, double rate_hz) {
  control::TractionConfig t;
  const YAML::Node n = ctl.node("traction");
  if (!n.IsDefined() || n.IsNull()) return t;
  MapReader r(n, "controller.traction", ctl.log());
  t.enabled = r.boolean("enabled", t.enabled);
  t.governor = r.boolean("governor", t.governor);
  for (const control::TractionParameter& p : control::traction_parameters()) {
    const NumberRule rule = p.min_open ? above_up_to(p.min, p.max) : in_range(p.min, p.max);
    t.*p.field = r.number(p.key, t.*p.field, rule);
  }
  if (t.load_filter_hz >= 0.5 * rate_hz) {
    const YAML::Node at = n["load_filter_hz"] ? n["load_filter_hz"] : n;
    ctl.log().add(at, "controller.traction.load_filter_hz",
                  "must be below half the control rate (" + std::to_string(0.5 * rate_hz) + " Hz)");
  }
  r.done();
  return t;
}

ControllerSpec read_controller(MapReader& parent, const fs::path& base_dir) {
  ControllerSpec c;
  MapReader r(parent.node("controller"), "controller", parent.log());
  std::vector<std::string> names(control::law_names().begin(), control::law_names().end());
  c.type = r.string("type", c.type, names);
  c.rate_hz = r.number("rate_hz", c.rate_hz, in_range(10.0, 2000.0));
  c.torque_limit_Nm = r.number("torque_limit_Nm", c.torque_limit_Nm, in_range(1e-3, 5000.0));
  c.torque_rate_limit_Nmps =
      r.number("torque_rate_limit_Nmps", c.torque_rate_limit_Nmps, greater_than(0.0));
  c.state_source = r.enumeration("state_source", c.state_source);
  c.assumed_theta = r.number("assumed_theta", c.assumed_theta, in_range(0.1, 100.0));
  // the EKF by default for the slip laws on the chair's own sensors, the chain otherwise
  const auto law = control::make_law(c.type);
  const bool slip_on_sensors = c.state_source == control::StateSource::kEstimated &&
                               law != nullptr && law->needs_friction_state();
  c.estimator = r.enumeration(
      "estimator", slip_on_sensors ? control::EstimatorKind::kEkf : control::EstimatorKind::kChain);
  c.traction = read_traction(r, c.rate_hz);

  // gains: a mapping, or a gains file (relative to the scenario) of the same law, both read
  // by the one reader of the gains format
  YAML::Node g = r.node("gains");
  if (g.IsDefined() && !g.IsNull()) {
    std::vector<gains::GainValue> values;
    if (g.IsScalar()) {
      const fs::path file = base_dir / g.Scalar();
      c.gains_file = fs::absolute(file).string();
      try {
        const gains::GainsDocument doc = gains::load_gains_file(file);
        gains::require_law(doc, c.type,
                           "the scenario's controller.type (" + parent.log().file() + ")");
        values = doc.gains;
      } catch (const input::SetupError& e) {
        parent.log().add(g, "controller.gains", e.what());
      }
    } else {
      for (const input::Issue& i :
           gains::read_gain_mapping(g, c.type, "controller.gains", &values)) {
        YAML::Mark m;
        m.line = i.line - 1;
        m.column = i.column - 1;
        parent.log().add_at(m, i.key_path, i.value, i.rule);
      }
    }
    for (const gains::GainValue& v : values) c.gains[v.name] = v.value;
  }
  r.done();
  return c;
}

// deploy: the path of the controller (library, SIL, HIL) and the runtime configuration
DeploySpec read_deploy(MapReader& parent, const fs::path& base_dir, const ControllerSpec& ctl) {
  DeploySpec d;
  MapReader r(parent.node("deploy"), "deploy", parent.log());
  d.mode = r.enumeration("mode", d.mode);
  d.allow_limited = r.boolean("allow_limited", false);
  if (r.node("command").IsDefined()) {
    d.command = r.optional_enumeration<DeployCommand>("command");
    d.command_line = r.node("command").Mark().line + 1;
  }
  if (const YAML::Node n = parent.self()["deploy"]; n.IsDefined()) d.line = n.Mark().line + 1;
  const std::string config = r.string("config", "");
  if (!config.empty()) {
    d.config = fs::absolute(base_dir / config);
    const std::string bad = input::regular_file_problem(d.config, input::kMaxYamlBytes);
    if (!bad.empty())
      parent.log().add(r.node("config"), "deploy.config", bad + " (" + d.config.string() + ")");
  }
  d.config_as_is = r.boolean("config_as_is", false);
  if (d.config_as_is && (d.mode != DeployMode::kHil || d.config.empty())) {
    parent.log().add(r.node("config_as_is"), "deploy.config_as_is",
                     "needs deploy.mode hil and deploy.config (the chair's configuration file)");
  }
  r.done();
  // the chair has no ground truth: a deployed controller runs on its estimates
  if (d.deployed() && ctl.state_source == control::StateSource::kOracle) {
    const YAML::Node c = parent.self()["controller"];
    parent.log().add(c.IsMap() && c["state_source"] ? c["state_source"] : r.node("mode"),
                     "controller.state_source",
                     "oracle cannot be deployed (deploy.mode " +
                         std::string(input::to_string(d.mode)) +
                         "): the chair runtime estimates its state; use estimated");
  }
  return d;
}

}  // namespace

fs::path default_model_path() {
  if (const char* dir = std::getenv("WHEELTWIN_MODEL_DIR")) return fs::path(dir) / "wheelchair.xml";
  return fs::path(WHEELTWIN_MODEL_DIR) / "wheelchair.xml";
}

Scenario parse_scenario(const std::string& text, const std::string& file_label,
                        const fs::path& base_dir) {
  return parse_scenario_node(load_document(text, file_label), file_label, base_dir, text);
}

Scenario parse_scenario_node(const YAML::Node& root, const std::string& file_label,
                             const fs::path& base_dir, const std::string& hash_text) {
  IssueLog log(file_label);
  Scenario s;
  s.file = file_label;
  s.source_sha256 = sha256_hex(hash_text);
  if (!root.IsDefined() || root.IsNull()) {
    log.add_at(YAML::Mark(), "<document>", "",
               "is empty: a scenario needs at least name, "
               "duration_s, initial_pose and reference");
    log.throw_if_any();
  }
  // a document that is no mapping has no keys to read: say so and stop
  if (!root.IsMap()) {
    log.add(root, "<document>", "must be a mapping of keys to values");
    log.throw_if_any();
  }
  MapReader r(root, "", log);
  // run families: expanded by the batch layer before a single scenario is validated
  for (const char* family : {"sweep", "monte_carlo"}) {
    if (r.has(family)) {
      log.add_at(r.node(family).Mark(), family, "<map>",
                 "expands to several runs: use wheeltwin batch (run and validate take one "
                 "scenario)");
    }
  }
  s.name = r.required_string("name");
  s.description = r.string("description", "");
  s.reported = r.string("reported", "");
  s.duration_s = r.required_number("duration_s", in_range(1e-3, 3600.0));
  s.seed = r.unsigned_integer("seed", 0);

  // model: relative to the scenario file, default the bundled chair
  const std::string model = r.string("model", "");
  s.model = model.empty() ? default_model_path() : fs::absolute(base_dir / model);
  if (const auto bad = input::regular_file_problem(s.model, input::kMaxModelBytes);
      !model.empty() && !bad.empty()) {
    log.add(root["model"], "model", bad + " (" + s.model.string() + ")");
  }

  {
    MapReader p(r.node("physics"), "physics", log);
    s.physics.timestep_s = p.number("timestep_s", s.physics.timestep_s, in_range(1e-5, 0.05));
    s.physics.integrator = p.enumeration("integrator", s.physics.integrator);
    p.done();
  }
  if (r.has("initial_pose")) {
    s.initial_pose = read_pose_node(r, "initial_pose");
  } else {
    r.missing("initial_pose");
    r.node("initial_pose");
  }
  s.reference = read_reference(r, s.initial_pose, s.duration_s);
  if (r.has("reference")) s.reference.line = r.node("reference").Mark().line + 1;
  s.controller = read_controller(r, base_dir);
  s.road = read_road(r);
  s.sensors = read_sensors(r, s.physics.timestep_s);
  {
    MapReader p(r.node("plant"), "plant", log);
    s.plant.occupant_kg = p.optional_number("occupant_kg", in_range(0.0, 250.0));
    s.plant.mass_scale = p.number("mass_scale", 1.0, in_range(0.1, 10.0));
    s.plant.inertia_scale = p.number("inertia_scale", 1.0, in_range(0.1, 10.0));
    s.plant.motor_constant_scale = p.number("motor_constant_scale", 1.0, in_range(0.5, 2.0));
    s.plant.wheel_damping_Nms = p.optional_number("wheel_damping_Nms", in_range(0.0, 10.0));
    p.done();
  }
  {
    MapReader p(r.node("expect"), "expect", log);
    s.expect.from_s = p.number("from_s", 0.0, at_least(0.0));
    s.expect.position_error_below_m =
        p.optional_number("position_error_below_m", greater_than(0.0));
    if (auto a = p.angle("heading_error_below", false)) s.expect.heading_error_below_rad = a;
    s.expect.speed_error_below_mps = p.optional_number("speed_error_below_mps", greater_than(0.0));
    s.expect.collision = p.boolean("collision", false);
    p.done();
  }
  {
    MapReader p(r.node("log"), "log", log);
    s.log.rate_hz = p.number("rate_hz", s.log.rate_hz, in_range(1.0, 10000.0));
    p.done();
  }
  s.deploy = read_deploy(r, base_dir, s.controller);
  s.faults = read_faults(r, s.deploy, s.duration_s);
  // trajectory mode streams reference frames: only dropping them is a command fault of it
  if (s.deploy.command == DeployCommand::kTrajectory) {
    for (const FaultSpec& f : s.faults) {
      if (f.target == "command" && f.kind != "off") {
        const YAML::Node d = root["deploy"];
        log.add_at(d["command"].Mark(), "deploy.command",
                   input::to_string(DeployCommand::kTrajectory),
                   "command fault kind '" + f.kind +
                       "' acts on velocity commands; use deploy.command: velocity (only the "
                       "command fault 'off' applies to reference frames)");
        break;
      }
    }
  }
  r.done();

  // rules across keys: rates must fit the physics step; located at whichever key was given
  auto located = [&root](const char* block, const char* key) {
    const YAML::Node b = root[block];
    if (b.IsMap() && b[key].IsDefined()) return std::make_pair(YAML::Node(b[key]), true);
    const YAML::Node p = root["physics"];
    if (p.IsMap() && p["timestep_s"].IsDefined())
      return std::make_pair(YAML::Node(p["timestep_s"]), false);
    return std::make_pair(YAML::Node(root), false);
  };
  const double steps_per_control = 1.0 / (s.controller.rate_hz * s.physics.timestep_s);
  if (log.empty() && std::abs(steps_per_control - std::round(steps_per_control)) > 1e-6) {
    const auto [node, given] = located("controller", "rate_hz");
    log.add_at(node.Mark(), "controller.rate_hz",
               std::to_string(s.controller.rate_hz) + (given ? "" : " (default)"),
               "the control period must be a whole number of physics steps (physics.timestep_s = " +
                   std::to_string(s.physics.timestep_s) + ")");
  }
  if (log.empty() && s.log.rate_hz > 1.0 / s.physics.timestep_s + 1e-9) {
    const auto [node, given] = located("log", "rate_hz");
    log.add_at(node.Mark(), "log.rate_hz",
               std::to_string(s.log.rate_hz) + (given ? "" : " (default)"),
               "must not exceed the physics rate 1/physics.timestep_s");
  }
  if (log.empty()) check_run_bounds(s, root, log);
  log.throw_if_any();
  return s;
}

Scenario load_scenario(const fs::path& path) {
  return parse_scenario(input::read_input_file(path, input::kMaxYamlBytes), path.string(),
                        path.parent_path());
}

Scenario load_base_scenario(const fs::path& path, bool* family) {
  const std::string text = input::read_input_file(path, input::kMaxYamlBytes);
  // strict parse first: a malformed file reports as a scenario would
  YAML::Node root = load_document(text, path.string());
  *family = root.IsMap() && (root["sweep"].IsDefined() || root["monte_carlo"].IsDefined());
  if (*family) {
    root.remove("sweep");
    root.remove("monte_carlo");
  }
  return parse_scenario_node(root, path.string(), path.parent_path(), text);
}

}  // namespace wheeltwin::scenario
