#include "wheeltwin/gains/gains_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/strict_yaml.hpp"

namespace wheeltwin::gains {
namespace {

// appends item to out, after sep unless out is empty (two appends: GCC 12 warns falsely on
// "" + std::string)
void append_joined(std::string& out, const char* sep, const std::string& item) {
  if (!out.empty()) out += sep;
  out += item;
}

input::Issue issue_at(const YAML::Mark& m, std::string key_path, std::string value,
                      std::string rule) {
  input::Issue i;
  i.line = m.line >= 0 ? m.line + 1 : 0;
  i.column = m.column >= 0 ? m.column + 1 : 0;
  i.key_path = std::move(key_path);
  i.value = std::move(value);
  i.rule = std::move(rule);
  return i;
}

std::string text_of(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "";
  if (n.IsScalar()) return n.Scalar();
  return n.IsMap() ? "<map>" : "<sequence>";
}

std::string range_rule(double lo, double hi, const char* unit) {
  std::ostringstream s;
  s << "must be in [" << lo << ", " << hi << "]";
  if (unit != nullptr && *unit != '\0') s << " " << unit;
  return s.str();
}

std::string law_list() {
  std::string s;
  for (const char* n : control::law_names()) append_joined(s, ", ", n);
  return s;
}

[[noreturn]] void throw_issues(const std::string& file, std::vector<input::Issue> issues) {
  for (input::Issue& i : issues) i.file = file;
  throw input::SetupError(std::move(issues));
}

GainsDocument parse_unguarded(const std::string& text, const std::string& file) {
  GainsDocument doc;
  doc.file = file;
  // strict YAML: one document, no duplicate keys, no control characters
  input::StrictDocument strict = input::parse_strict(text, file);
  if (!strict.problems.empty()) throw input::SetupError(std::move(strict.problems));
  const YAML::Node root = strict.root;
  if (!root.IsMap()) {
    throw_issues(file, {issue_at(root.Mark(), "<document>", text_of(root),
                                 "a gains file is a mapping with law: and gains:")});
  }
  std::vector<input::Issue> issues;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key != "law" && key != "gains")
      issues.push_back(issue_at(kv.first.Mark(), key, "", "unknown key (law, gains)"));
  }
  const YAML::Node law = root["law"];
  if (!law.IsDefined()) {
    issues.push_back(issue_at(root.Mark(), "law", "",
                              "is required: the law the gains belong to (" + law_list() + ")"));
  } else if (!law.IsScalar() || !control::make_law(law.Scalar())) {
    issues.push_back(issue_at(law.Mark(), "law", text_of(law), "unknown law (" + law_list() + ")"));
  } else {
    doc.law = law.Scalar();
    doc.law_line = law.Mark().line + 1;
    doc.law_column = law.Mark().column + 1;
  }
  const YAML::Node g = root["gains"];
  if (!g.IsDefined()) {
    issues.push_back(issue_at(root.Mark(), "gains", "", "is required: a mapping of gain to value"));
  } else if (!doc.law.empty()) {
    const auto found = read_gain_mapping(g, doc.law, "gains", &doc.gains);
    issues.insert(issues.end(), found.begin(), found.end());
  }
  if (!issues.empty()) throw_issues(file, issues);
  return doc;
}

}  // namespace

std::vector<input::Issue> read_gain_mapping(const YAML::Node& node, const std::string& law,
                                            const std::string& key_path,
                                            std::vector<GainValue>* out) {
  std::vector<input::Issue> issues;
  const auto made = control::make_law(law);
  if (!made) {
    issues.push_back(issue_at(node.Mark(), key_path, "", "unknown law '" + law + "'"));
    return issues;
  }
  if (!node.IsMap()) {
    issues.push_back(
        issue_at(node.Mark(), key_path, text_of(node), "must be a mapping of gain name to number"));
    return issues;
  }
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : text_of(kv.first);
    const std::string path = key_path + "." + key;
    const control::GainSpec* spec = control::find_gain(made->gain_specs(), key);
    if (spec == nullptr) {
      std::string names;
      for (const control::GainSpec& s : made->gain_specs()) append_joined(names, ", ", s.name);
      issues.push_back(issue_at(kv.first.Mark(), path, "",
                                "unknown key: not a gain of law '" + law + "' (" + names + ")"));
      continue;
    }
    if (!seen.insert(key).second) {
      issues.push_back(issue_at(kv.first.Mark(), path, "", "repeated key"));
      continue;
    }
    const YAML::Node& v = kv.second;
    const std::string text = text_of(v);
    char* end = nullptr;
    const double x = v.IsScalar() ? std::strtod(text.c_str(), &end) : 0.0;
    if (!v.IsScalar() || text.empty() || end != text.c_str() + text.size() || !std::isfinite(x)) {
      issues.push_back(issue_at(v.Mark(), path, text, "must be a finite number"));
    } else if (!(x >= spec->min_value && x <= spec->max_value)) {
      issues.push_back(
          issue_at(v.Mark(), path, text, range_rule(spec->min_value, spec->max_value, nullptr)));
    } else {
      out->push_back({spec->name, x});
    }
  }
  return issues;
}

GainsDocument parse_gains_document(const std::string& text, const std::string& file) {
  try {
    GainsDocument doc = parse_unguarded(text, file);
    doc.text = text;
    return doc;
  } catch (const YAML::Exception& e) {
    throw_issues(file, {issue_at(e.mark, "<document>", "", e.msg)});
  }
}

GainsDocument load_gains_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = input::read_input_file(path, kMaxGainsFileBytes);
  } catch (const input::SetupError& e) {
    throw input::SetupError(input::Issue{path.string(), 1, 1, "(file)", path.string(), e.rule()});
  }
  return parse_gains_document(text, path.string());
}

void require_law(const GainsDocument& doc, const std::string& law, const std::string& context) {
  if (doc.law == law) return;
  throw input::SetupError(input::Issue{doc.file, doc.law_line, doc.law_column, "law", doc.law,
                                       "these gains belong to law " + doc.law + ", but " + context +
                                           " is " + law +
                                           ": gains of another law cannot be loaded"});
}

std::string format_gains_document(const std::string& law, std::span<const GainValue> gains,
                                  const std::string& comment) {
  std::string out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  out += "law: " + law + "\n";
  out += "gains:\n";
  for (const GainValue& g : gains) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", g.value);
    out += "  " + g.name + ": " + buf + "\n";
  }
  return out;
}

}  // namespace wheeltwin::gains
