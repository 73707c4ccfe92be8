#include "wheeltwin/scenario/yaml_reader.hpp"

#include <cmath>
#include <sstream>

#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/strict_yaml.hpp"

namespace wheeltwin::scenario {
namespace {

// longest string value (names, descriptions, paths): a run family copies it into every run
constexpr std::size_t kMaxStringBytes = 10000;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void IssueLog::add(const YAML::Node& node, const std::string& key_path, const std::string& rule) {
  add_at(node.Mark(), key_path, node_text(node), rule);
}

void IssueLog::add_at(const YAML::Mark& mark, const std::string& key_path, const std::string& value,
                      const std::string& rule) {
  input::Issue i;
  i.file = file_;
  // a node of no position (absent, or built rather than parsed): the document's start
  i.line = mark.line >= 0 ? mark.line + 1 : 1;
  i.column = mark.column >= 0 ? mark.column + 1 : 1;
  i.exact = mark.line >= 0;
  i.key_path = key_path;
  i.value = value;
  i.rule = rule;
  issues_.push_back(std::move(i));
}

void IssueLog::throw_if_any() const {
  if (!issues_.empty()) throw input::SetupError(issues_);
}

std::string node_text(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "";
  if (node.IsScalar()) return node.Scalar();
  if (node.IsMap()) return "<map>";
  if (node.IsSequence()) return "<sequence>";
  return "";
}

NumberRule greater_than(double lo) {
  return [lo](double v) { return v > lo ? std::string() : "must be > " + fmt(lo); };
}

NumberRule at_least(double lo) {
  return [lo](double v) { return v >= lo ? std::string() : "must be >= " + fmt(lo); };
}

NumberRule in_range(double lo, double hi) {
  return [lo, hi](double v) {
    return (v >= lo && v <= hi) ? std::string() : "must be in [" + fmt(lo) + ", " + fmt(hi) + "]";
  };
}

NumberRule above_up_to(double lo, double hi) {
  return [lo, hi](double v) {
    return (v > lo && v <= hi) ? std::string() : "must be in (" + fmt(lo) + ", " + fmt(hi) + "]";
  };
}

NumberRule any_finite() {
  return [](double) { return std::string(); };
}

NumberRule magnitude_at_most(double limit) {
  return [limit](double v) {
    return std::abs(v) <= limit ? std::string()
                                : "must be in [-" + fmt(limit) + ", " + fmt(limit) + "]";
  };
}

YAML::Node load_document(const std::string& text, const std::string& file_label) {
  input::StrictDocument d = input::parse_strict(text, file_label);
  if (d.problems.empty()) return d.root;
  throw input::SetupError(std::move(d.problems));
}

YAML::Node load_document_file(const std::filesystem::path& file) {
  std::string text;
  try {
    text = input::read_input_file(file, input::kMaxYamlBytes);
  } catch (const input::SetupError& e) {
    throw input::SetupError(input::Issue{file.string(), 0, 0, "<file>", "", e.rule()});
  }
  return load_document(text, file.string());
}

MapReader::MapReader(const YAML::Node& node, std::string path, IssueLog& log,
                     const YAML::Mark& where_absent)
    : node_(node), path_(std::move(path)), log_(log), where_absent_(where_absent) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    log_.add(node_, path_.empty() ? "<document>" : path_, "must be a mapping of keys to values");
    valid_ = false;
  }
}

std::string MapReader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool MapReader::has(const std::string& key) const {
  return valid_ && node_.IsMap() && node_[key].IsDefined();
}

YAML::Node MapReader::node(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

std::optional<double> MapReader::parse_number(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) {
    log_.add(n, child_path(key), "must be a number");
    return std::nullopt;
  }
  const std::string& text = n.Scalar();
  // yaml-cpp accepts "1e3" and ".inf"; reject anything not fully numeric or not finite
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    log_.add(n, child_path(key), "must be a finite number");
    return std::nullopt;
  }
  return v;
}

double MapReader::number(const std::string& key, double fallback, const NumberRule& rule) {
  const auto v = optional_number(key, rule);
  return v ? *v : fallback;
}

std::optional<double> MapReader::optional_number(const std::string& key, const NumberRule& rule) {
  YAML::Node n = node(key);
  if (!n.IsDefined()) return std::nullopt;
  const auto v = parse_number(n, key);
  if (!v) return std::nullopt;
  const std::string violated = rule(*v);
  if (!violated.empty()) {
    log_.add(n, child_path(key), violated);
    return std::nullopt;
  }
  return v;
}

double MapReader::required_number(const std::string& key, const NumberRule& rule) {
  if (!has(key)) {
    missing(key);
    read_.insert(key);
    return 0.0;
  }
  return number(key, 0.0, rule);
}

std::string MapReader::string(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  YAML::Node n = node(key);
  if (!n.IsDefined()) return fallback;
  if (!n.IsScalar()) {
    log_.add(n, child_path(key), "must be a string");
    return fallback;
  }
  const std::string v = n.Scalar();
  if (const auto bad = input::text_problem(v)) {
    log_.add_at(n.Mark(), child_path(key), "", "must be printable text: " + *bad);
    return fallback;
  }
  if (v.size() > kMaxStringBytes) {
    log_.add_at(n.Mark(), child_path(key), v.substr(0, 40) + "...",
                "must be at most " + std::to_string(kMaxStringBytes) + " bytes long");
    return fallback;
  }
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& a : allowed) {
      ok = ok || a == v;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) {
      log_.add(n, child_path(key), "must be one of: " + list);
      return fallback;
    }
  }
  return v;
}

std::string MapReader::required_string(const std::string& key,
                                       const std::vector<std::string>& allowed) {
  if (!has(key)) {
    missing(key);
    read_.insert(key);
    return "";
  }
  return string(key, "", allowed);
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  YAML::Node n = node(key);
  if (!n.IsDefined()) return fallback;
  bool v = fallback;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    log_.add(n, child_path(key), "must be true or false");
    return fallback;
  }
  return v;
}

std::uint64_t MapReader::unsigned_integer(const std::string& key, std::uint64_t fallback) {
  YAML::Node n = node(key);
  if (!n.IsDefined()) return fallback;
  const std::string text = n.IsScalar() ? n.Scalar() : "";
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || end != text.c_str() + text.size()) {
    log_.add(n, child_path(key), "must be a non-negative integer");
    return fallback;
  }
  return v;
}

std::optional<double> MapReader::angle(const std::string& stem, bool required) {
  const bool deg = has(stem + "_deg");
  const bool rad = has(stem + "_rad");
  read_.insert(stem + "_deg");
  read_.insert(stem + "_rad");
  if (deg && rad) {
    log_.add(node_[stem + "_rad"], child_path(stem + "_rad"),
             "give the angle once: " + stem + "_deg or " + stem + "_rad, not both");
    return std::nullopt;
  }
  if (!deg && !rad) {
    if (required) missing(stem + "_deg", "is required (or " + stem + "_rad)");
    return std::nullopt;
  }
  const std::string key = stem + (deg ? "_deg" : "_rad");
  const auto v = parse_number(node_[key], key);
  if (!v) return std::nullopt;
  const double a = deg ? *v * M_PI / 180.0 : *v;
  if (std::abs(a) > kMaxAngle_rad) {
    log_.add(node_[key], child_path(key),
             deg ? "must be in [-3600, 3600] deg" : "must be in [-62.83, 62.83] rad");
    return std::nullopt;
  }
  return a;
}

void MapReader::missing(const std::string& key, const std::string& rule) {
  log_.add_at(node_.IsDefined() ? node_.Mark() : where_absent_, child_path(key), "", rule);
}

void MapReader::done() {
  if (!valid_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key)) log_.add_at(kv.first.Mark(), child_path(key), "", "unknown key");
  }
}

}  // namespace wheeltwin::scenario
