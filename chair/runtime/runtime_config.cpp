#include "wheeltwin/runtime/runtime_config.hpp"

#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/strict_yaml.hpp"

namespace wheeltwin::runtime {
namespace {

// gains of law into a GainSet, whose names view the law's static GainSpec names
void set_gains(const std::vector<gains::GainValue>& values, const std::string& law,
               control::GainSet* out) {
  const auto made = control::make_law(law);
  for (const gains::GainValue& v : values) {
    const control::GainSpec* spec = control::find_gain(made->gain_specs(), v.name);
    if (!out->set(spec->name, v.value)) throw input::SetupError(law, "too many gains");
  }
}

// a gains file on top of c: its law must be c's (context names where c's law comes from)
void apply_gains_document(const std::string& path, const std::string& context, RuntimeConfig* c) {
  const gains::GainsDocument doc = gains::load_gains_file(path);
  gains::require_law(doc, c->law, context);
  set_gains(doc.gains, c->law, &c->gains);
  c->gains_file_text = doc.text;
}

// reads one YAML document, turning every problem into "file:line:column: key = value: rule"
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& rule) const {
    const YAML::Mark m = node.Mark();
    throw input::SetupError(input::Issue{name_, m.line >= 0 ? m.line + 1 : 0,
                                         m.column >= 0 ? m.column + 1 : 0, path, text(node), rule});
  }

  // a mapping whose keys are all in allowed
  void mapping(const YAML::Node& node, const std::string& path,
               std::initializer_list<const char*> allowed) const {
    mapping(node, path, std::span<const char* const>(allowed.begin(), allowed.size()));
  }
  void mapping(const YAML::Node& node, const std::string& path,
               std::span<const char* const> allowed) const {
    if (!node.IsMap()) fail(node, path, "must be a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) fail(kv.first, join(path, key), "unknown key");
    }
  }

  // a number in [lo, hi] when present
  void number(const YAML::Node& parent, const std::string& path, const char* key, double lo,
              double hi, double* out) const {
    const YAML::Node n = parent[key];
    if (!n) return;
    const std::string p = join(path, key);
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, p, "must be a number");
    if (!std::isfinite(v)) fail(n, p, "must be finite");
    if (v < lo || v > hi) {
      std::ostringstream r;
      r << "must be in [" << lo << ", " << hi << "]";
      fail(n, p, r.str());
    }
    *out = v;
  }

  void string(const YAML::Node& parent, const std::string& path, const char* key,
              std::string* out) const {
    const YAML::Node n = parent[key];
    if (!n) return;
    if (!n.IsScalar()) fail(n, join(path, key), "must be a string");
    if (const auto bad = input::text_problem(n.Scalar())) {
      fail(n, join(path, key), "must be printable text: " + *bad);
    }
    *out = n.as<std::string>();
  }

  void boolean(const YAML::Node& parent, const std::string& path, const char* key,
               bool* out) const {
    const YAML::Node n = parent[key];
    if (!n) return;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, *out))
      fail(n, join(path, key), "must be true or false");
  }

  // a whole number in [0, hi]: ports, key ids
  void whole(const YAML::Node& parent, const std::string& path, const char* key, double hi,
             std::uint16_t* out) const {
    double v = *out;
    number(parent, path, key, 0, hi, &v);
    if (v != std::floor(v)) fail(parent[key], join(path, key), "must be a whole number");
    *out = static_cast<std::uint16_t>(v);
  }

  void port(const YAML::Node& parent, const std::string& path, const char* key,
            std::uint16_t* out) const {
    whole(parent, path, key, 65535, out);
  }

  // a dotted IPv4 address, as the link binds and sends to
  void ipv4(const YAML::Node& parent, const std::string& path, const char* key,
            std::string* out) const {
    string(parent, path, key, out);
    in_addr a{};
    if (parent[key] && inet_pton(AF_INET, out->c_str(), &a) != 1) {
      fail(parent[key], join(path, key), "must be a dotted IPv4 address, e.g. 127.0.0.1");
    }
  }

  // "file:line:column" of a node
  std::string where(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    return name_ + ":" + std::to_string(m.line >= 0 ? m.line + 1 : 0) + ":" +
           std::to_string(m.column >= 0 ? m.column + 1 : 0);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  static std::string text(const YAML::Node& n) {
    if (!n || n.IsNull()) return "null";
    if (n.IsScalar()) return n.Scalar();
    return n.IsMap() ? "{...}" : "[...]";
  }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// gains given inline: the one reader of the gains format, its first issue as the error
void read_gains(const Reader& r, const YAML::Node& node, const std::string& path,
                const std::string& law, control::GainSet* gains) {
  std::vector<gains::GainValue> values;
  const auto issues = gains::read_gain_mapping(node, law, path, &values);
  if (!issues.empty()) {
    input::Issue first = issues.front();
    first.file = r.name();
    throw input::SetupError(std::move(first));
  }
  set_gains(values, law, gains);
}

// controller.gains: a mapping, or a gains file (relative to the configuration's folder)
// whose law must be the configuration's
void read_controller_gains(const Reader& r, const YAML::Node& node, RuntimeConfig* c) {
  if (node.IsScalar() && !node.IsNull()) {
    const std::filesystem::path file =
        std::filesystem::path(r.name()).parent_path() / node.Scalar();
    const std::string where = "controller.type of " + r.name();
    c->gains_source = file.string() + " (controller.gains of " + r.name() + ")";
    // located at the configuration's key first, then in the gains file
    try {
      apply_gains_document(file.string(), where, c);
    } catch (const input::SetupError& e) {
      r.fail(node, "controller.gains", e.what());
    }
    return;
  }
  read_gains(r, node, "controller.gains", c->law, &c->gains);
  c->gains_source = r.name() + " controller.gains";
}

void read_endpoint(const Reader& r, const YAML::Node& node, const std::string& path,
                   EndpointConfig* e) {
  if (!node) return;
  r.mapping(node, path, {"bind_host", "bind_port", "peer_host", "peer_port"});
  r.ipv4(node, path, "bind_host", &e->bind_host);
  r.port(node, path, "bind_port", &e->bind_port);
  r.ipv4(node, path, "peer_host", &e->peer_host);
  r.port(node, path, "peer_port", &e->peer_port);
}

// one strict document: duplicate keys, a second document, control characters are errors
YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  input::StrictDocument d = input::parse_strict(text, name);
  if (d.problems.empty()) return d.root;
  input::Issue first = d.problems.front();
  first.value = "?";
  throw input::SetupError(std::move(first));
}

// a regular file of bounded size (a device or FIFO would hang the chair's start)
std::string read_file(const std::string& path) {
  try {
    return input::read_input_file(path, input::kMaxYamlBytes);
  } catch (const input::SetupError& e) {
    throw input::SetupError(input::Issue{path, 0, 0, "(file)", path, e.rule()});
  }
}

// yaml-cpp's own exceptions (bad conversions, odd keys) become positioned set-up errors
template <typename Fn>
auto positioned(const std::string& name, Fn&& fn) {
  try {
    return fn();
  } catch (const YAML::Exception& e) {
    throw input::SetupError(
        input::Issue{name, e.mark.line + 1, e.mark.column + 1, "(document)", "?", e.msg});
  }
}

// the numbers of each numeric section with their ranges, in file order; at<m...> is the
// field reached from a RuntimeConfig through the member pointers m...
template <auto... Members>
double& at(RuntimeConfig& c) noexcept {
  return (c.*....*Members);
}
using R = RuntimeConfig;
using L = control::LoopConfig;
using P = control::PlatformParams;
using M = MotorParams;
using S = SafetyLimits;
using Q = SensorLimits;
constexpr ConfigNumber kPlatform[] = {
    {"m_kg", 1e-3, 1e4, at<&R::loop, &L::platform, &P::m_kg>},
    {"m_w_kg", 1e-3, 1e3, at<&R::loop, &L::platform, &P::m_w_kg>},
    {"I_kgm2", 1e-4, 1e4, at<&R::loop, &L::platform, &P::I_kgm2>},
    {"I_w_kgm2", 1e-6, 1e2, at<&R::loop, &L::platform, &P::I_w_kgm2>},
    {"R_m", 1e-3, 5.0, at<&R::loop, &L::platform, &P::R_m>},
    {"r_m", 1e-3, 2.0, at<&R::loop, &L::platform, &P::r_m>},
    {"d_m", -2.0, 2.0, at<&R::loop, &L::platform, &P::d_m>},
    {"h_cg_m", 0.0, 5.0, at<&R::loop, &L::platform, &P::h_cg_m>},
    {"wheelbase_m", 0.0, 5.0, at<&R::loop, &L::platform, &P::wheelbase_m>},
};
constexpr ConfigNumber kLoop[] = {
    {"rate_hz", 10.0, 2000.0, at<&R::loop, &L::rate_hz>},
    {"torque_limit_Nm", 1e-3, 1e4, at<&R::loop, &L::torque_limit_Nm>},
    {"torque_rate_limit_Nmps", 1e-3, 1e7, at<&R::loop, &L::torque_rate_limit_Nmps>},
    {"max_input_age_s", 1e-4, 1.0, at<&R::loop, &L::max_input_age_s>},
};
constexpr ConfigNumber kMotor[] = {
    {"supply_V", 1.0, 100.0, at<&R::motor, &M::supply_V>},
    {"torque_constant_NmpA", 1e-4, 1e3, at<&R::motor, &M::torque_constant_NmpA>},
    {"back_emf_Vsprad", 0.0, 1e3, at<&R::motor, &M::back_emf_Vsprad>},
    {"resistance_ohm", 1e-4, 1e3, at<&R::motor, &M::resistance_ohm>},
    {"current_limit_A", 1e-3, 1e3, at<&R::motor, &M::current_limit_A>},
};
constexpr ConfigNumber kSafety[] = {
    {"obstacle_stop_m", 0.2, 6.0, at<&R::safety, &S::obstacle_stop_m>},
    {"over_temperature_C", 60.0, 70.0, at<&R::safety, &S::over_temperature_C>},
    {"temperature_hysteresis_C", 0.0, 29.0, at<&R::safety, &S::temperature_hysteresis_C>},
    {"accel_limit_mps2", 0.05, 1.0, at<&R::safety, &S::accel_limit_mps2>},
    {"emergency_decel_mps2", 0.05, 3.0, at<&R::safety, &S::emergency_decel_mps2>},
    {"speed_limit_mps", 0.01, 3.0, at<&R::safety, &S::speed_limit_mps>},
    {"yaw_rate_limit_radps", 0.01, 5.0, at<&R::safety, &S::yaw_rate_limit_radps>},
    {"yaw_accel_limit_radps2", 0.01, 20.0, at<&R::safety, &S::yaw_accel_limit_radps2>},
    {"yaw_emergency_decel_radps2", 0.01, 40.0, at<&R::safety, &S::yaw_emergency_decel_radps2>},
    {"command_timeout_s", 0.005, 0.49, at<&R::safety, &S::command_timeout_s>},
    {"watchdog_stop_s", 0.01, 0.5, at<&R::safety, &S::watchdog_stop_s>},
    {"loop_overrun_s", 0.01, 0.05, at<&R::safety, &S::loop_overrun_s>},
    {"joystick_neutral", 0.001, 0.49, at<&R::safety, &S::joystick_neutral>},
};
constexpr ConfigNumber kSensors[] = {
    {"max_wheel_speed_radps", 0.1, 1e3, at<&R::sensors, &Q::max_wheel_speed_radps>},
    {"max_wheel_accel_radps2", 1.0, 1e5, at<&R::sensors, &Q::max_wheel_accel_radps2>},
    {"angle_tolerance_rad", 1e-5, 1.0, at<&R::sensors, &Q::angle_tolerance_rad>},
    {"max_tilt_rad", 0.01, 1.49, at<&R::sensors, &Q::max_tilt_rad>},
    {"max_body_rate_radps", 0.1, 100.0, at<&R::sensors, &Q::max_body_rate_radps>},
    {"max_specific_force_mps2", 10.0, 500.0, at<&R::sensors, &Q::max_specific_force_mps2>},
    {"impact_mps2", 0.1, 500.0, at<&R::sensors, &Q::impact_mps2>},
    {"window_s", 1e-3, 10.0, at<&R::sensors, &Q::window_s>},
    {"yaw_tolerance_rad", 1e-4, 3.0, at<&R::sensors, &Q::yaw_tolerance_rad>},
    {"max_sample_gap_s", 1e-4, 1.0, at<&R::sensors, &Q::max_sample_gap_s>},
    {"timestamp_jitter_s", 0.0, 0.1, at<&R::sensors, &Q::timestamp_jitter_s>},
};
constexpr ConfigSection kSections[] = {{"platform", kPlatform},
                                       {"loop", kLoop},
                                       {"motor", kMotor},
                                       {"safety", kSafety},
                                       {"sensors", kSensors}};

RuntimeConfig parse_config_unguarded(const std::string& text, const std::string& name) {
  const Reader r(name);
  const YAML::Node root = parse_yaml(text, name);
  RuntimeConfig c;
  c.source = name;
  c.host_link.bind_port = 47810;
  c.host_link.peer_port = 47811;
  c.chair_link.bind_port = 47812;
  c.chair_link.peer_port = 47813;
  // the chair of models/wheelchair.xml with its 75 kg occupant (models/README.md, derived table;
  // r is the loaded rolling radius the twin derives, which odometry needs)
  c.loop.platform = {196.6, 3.0, 9.13, 0.1609, 0.27, 0.1697, 0.1661, 9.81, 0.440, 0.47};
  if (!root || root.IsNull()) return c;
  r.mapping(root, "",
            {"controller", "gains", "platform", "loop", "motor", "safety", "sensors", "hardware",
             "local_reset", "link", "logging", "traction"});

  // controller: type first, gains checked against that law; the estimator by default the
  // EKF for the slip laws (the chair runs on its own sensors), the chain otherwise
  std::string estimator;
  if (const YAML::Node ctl = root["controller"]) {
    r.mapping(ctl, "controller", {"type", "gains", "estimator"});
    r.string(ctl, "controller", "type", &c.law);
    if (!control::make_law(c.law)) r.fail(ctl["type"], "controller.type", "unknown law");
    r.string(ctl, "controller", "estimator", &estimator);
    if (!estimator.empty() && estimator != "chain" && estimator != "ekf") {
      r.fail(ctl["estimator"], "controller.estimator", "must be one of chain, ekf");
    }
    if (ctl["gains"]) read_controller_gains(r, ctl["gains"], &c);
  }
  if (estimator.empty()) {
    const auto law = control::make_law(c.law);
    estimator = law && law->needs_friction_state() ? "ekf" : "chain";
  }
  c.loop.estimator =
      estimator == "ekf" ? control::EstimatorKind::kEkf : control::EstimatorKind::kChain;
  if (root["gains"]) {
    read_gains(r, root["gains"], "gains", c.law, &c.gains);
    c.gains_source = r.name() + " gains";
  }

  // the numeric sections, each number in range, then the sections checked as a whole
  for (const ConfigSection& section : numeric_sections()) {
    const YAML::Node n = root[section.name];
    if (!n) continue;
    std::vector<const char*> keys;
    for (const ConfigNumber& f : section.numbers) keys.push_back(f.key);
    r.mapping(n, section.name, keys);
    for (const ConfigNumber& f : section.numbers)
      r.number(n, section.name, f.key, f.min, f.max, &f.at(c));
  }
  if (const YAML::Node n = root["safety"]) {
    if (const char* rule = validate(c.safety)) r.fail(n, "safety", rule);
  }
  if (const YAML::Node n = root["sensors"]) {
    if (const char* rule = validate(c.sensors)) r.fail(n, "sensors", rule);
  }

  // traction: the stage's switches and numbers, in the library's ranges
  if (const YAML::Node n = root["traction"]) {
    std::vector<const char*> keys{"enabled", "governor"};
    for (const control::TractionParameter& p : control::traction_parameters())
      keys.push_back(p.key);
    r.mapping(n, "traction", keys);
    control::TractionConfig& t = c.loop.traction;
    r.boolean(n, "traction", "enabled", &t.enabled);
    r.boolean(n, "traction", "governor", &t.governor);
    for (const control::TractionParameter& p : control::traction_parameters()) {
      r.number(n, "traction", p.key, p.min, p.max, &(t.*p.field));
      if (p.min_open && n[p.key] && !(t.*p.field > p.min)) {
        r.fail(n[p.key], std::string("traction.") + p.key, "must be > " + std::to_string(p.min));
      }
    }
  }

  // hardware backend
  if (const YAML::Node n = root["hardware"]) {
    r.mapping(n, "hardware", {"backend"});
    std::string b = "sim";
    r.string(n, "hardware", "backend", &b);
    c.backend_explicit = static_cast<bool>(n["backend"]);
    if (b == "sim") {
      c.backend = Backend::kSim;
    } else if (b == "link") {
      c.backend = Backend::kLink;
    } else {
      r.fail(n["backend"], "hardware.backend", "must be sim or link");
    }
  }

  // local reset inputs: never a link frame
  if (const YAML::Node n = root["local_reset"]) {
    r.mapping(n, "local_reset", {"console", "fifo", "gpio_value", "gpio_active_low"});
    r.boolean(n, "local_reset", "console", &c.local_reset.console);
    r.string(n, "local_reset", "fifo", &c.local_reset.fifo);
    r.string(n, "local_reset", "gpio_value", &c.local_reset.gpio_value);
    r.boolean(n, "local_reset", "gpio_active_low", &c.local_reset.gpio_active_low);
  }

  // link: key, frame age, endpoints
  if (const YAML::Node n = root["link"]) {
    r.mapping(n, "link", {"key_file", "key_id", "max_age_s", "host", "chair"});
    r.string(n, "link", "key_file", &c.key_file);
    // a relative key file lies next to the configuration, wherever the runtime starts
    if (!c.key_file.empty() && std::filesystem::path(c.key_file).is_relative()) {
      c.key_file = (std::filesystem::path(r.name()).parent_path() / c.key_file).string();
    }
    if (n["key_file"]) c.key_file_location = r.where(n["key_file"]);
    std::uint16_t key_id = c.host_link.session.key_id;
    r.whole(n, "link", "key_id", 65535, &key_id);
    double max_age = c.host_link.session.max_age_s;
    r.number(n, "link", "max_age_s", 0.001, 0.1, &max_age);
    for (EndpointConfig* e : {&c.host_link, &c.chair_link}) {
      e->session.key_id = key_id;
      e->session.max_age_s = max_age;
    }
    read_endpoint(r, n["host"], "link.host", &c.host_link);
    read_endpoint(r, n["chair"], "link.chair", &c.chair_link);
  }
  // logging: the flight recorder's target, file size cap, files kept and ring size
  if (const YAML::Node n = root["logging"]) {
    r.mapping(n, "logging", {"path", "max_file_mb", "max_files", "ring_records"});
    r.string(n, "logging", "path", &c.logging.path);
    flightlog::WriterOptions& w = c.logging.writer;
    r.number(n, "logging", "max_file_mb", 0.01, 1e6, &w.max_file_mb);
    double files = w.max_files;
    r.number(n, "logging", "max_files", 0, 1e6, &files);
    if (files != std::floor(files))
      r.fail(n["max_files"], "logging.max_files", "must be an integer");
    w.max_files = static_cast<int>(files);
    double ring = static_cast<double>(w.ring_records);
    r.number(n, "logging", "ring_records", 16, 1 << 22, &ring);
    if (ring != std::floor(ring))
      r.fail(n["ring_records"], "logging.ring_records", "must be an integer");
    w.ring_records = static_cast<std::size_t>(ring);
  }
  if (c.backend == Backend::kLink && c.key_file.empty()) {
    r.fail(root["hardware"]["backend"], "link.key_file", "required by the link backend");
  }

  // the library's own checks, as a last line
  control::ControlLoop probe;
  if (probe.configure(c.loop, c.law, c.gains) != control::Status::kOk) {
    r.fail(root, "(controller)", "rejected by control::ControlLoop::configure");
  }
  return c;
}

}  // namespace

std::span<const ConfigSection> numeric_sections() noexcept {
  return kSections;
}

RuntimeConfig parse_config(const std::string& text, const std::string& name) {
  RuntimeConfig c = positioned(name, [&] { return parse_config_unguarded(text, name); });
  c.config_name = name;
  c.config_text = text;
  return c;
}

RuntimeConfig load_config(const std::string& path) {
  return parse_config(read_file(path), path);
}

void apply_gains_file(const std::string& path, RuntimeConfig* config) {
  const std::string context = "the configuration's law (controller.type of " + config->source + ")";
  apply_gains_document(path, context, config);
  config->gains_source = path + " (--gains)";
}

}  // namespace wheeltwin::runtime
