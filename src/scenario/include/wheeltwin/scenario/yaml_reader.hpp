// Typed, located access to a YAML mapping for the loaders: every read names its key path,
// every violation becomes an Issue with file, line and column, and keys nobody read are
// reported as unknown.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "wheeltwin/input/enum_names.hpp"
#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::scenario {

/// Collects Issues for one file.
class IssueLog {
 public:
  explicit IssueLog(std::string file) : file_(std::move(file)) {}
  /// Records a violated rule at node (its position, its scalar text).
  void add(const YAML::Node& node, const std::string& key_path, const std::string& rule);
  /// Records a violated rule at a known position with an explicit value text.
  void add_at(const YAML::Mark& mark, const std::string& key_path, const std::string& value,
              const std::string& rule);
  bool empty() const noexcept { return issues_.empty(); }
  const std::string& file() const noexcept { return file_; }
  /// Throws input::SetupError when any issue was recorded.
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<input::Issue> issues_;
};

/// A rule on a number: returns an empty string when v passes, else the rule's wording.
using NumberRule = std::function<std::string(double v)>;

/// v > lo.
NumberRule greater_than(double lo);
/// v >= lo.
NumberRule at_least(double lo);
/// lo <= v <= hi.
NumberRule in_range(double lo, double hi);
/// lo < v <= hi.
NumberRule above_up_to(double lo, double hi);
/// Any finite value.
NumberRule any_finite();
/// |v| <= limit: a coordinate, an offset, an amplitude.
NumberRule magnitude_at_most(double limit);

/// Largest coordinate of a scenario (positions, vertices, centres) [m].
inline constexpr double kMaxCoordinate_m = 1e5;
/// Largest angle of a scenario: ten turns [rad].
inline constexpr double kMaxAngle_rad = 20.0 * 3.14159265358979323846;

/// Reads one YAML mapping. Call done() after the last read to report unknown keys.
class MapReader {
 public:
  /// node must be a mapping (a null node is treated as an empty mapping); otherwise an
  /// issue is recorded and every read returns its default.
  /// where_absent locates the missing keys of an absent block (the parent's position); by
  /// default they are located at the document's start.
  MapReader(const YAML::Node& node, std::string path, IssueLog& log,
            const YAML::Mark& where_absent = YAML::Mark());

  /// Key path of a child: "path.key".
  std::string child_path(const std::string& key) const;
  bool has(const std::string& key) const;
  /// The child node (marks it as read); an undefined node when absent.
  YAML::Node node(const std::string& key);

  double number(const std::string& key, double fallback, const NumberRule& rule);
  std::optional<double> optional_number(const std::string& key, const NumberRule& rule);
  double required_number(const std::string& key, const NumberRule& rule);
  std::string string(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed = {});
  std::string required_string(const std::string& key, const std::vector<std::string>& allowed = {});
  /// An enumerated value, one of the names of its input::EnumNames table (an issue lists
  /// them); fallback when absent or not one of them.
  template <input::NamedEnum E>
  E enumeration(const std::string& key, E fallback) {
    return input::parse<E>(string(key, input::to_string(fallback), input::names<E>()))
        .value_or(fallback);
  }
  /// As enumeration(), nullopt when absent or not one of the names.
  template <input::NamedEnum E>
  std::optional<E> optional_enumeration(const std::string& key) {
    if (!has(key)) {
      node(key);
      return std::nullopt;
    }
    return input::parse<E>(string(key, "", input::names<E>()));
  }
  bool boolean(const std::string& key, bool fallback);
  std::uint64_t unsigned_integer(const std::string& key, std::uint64_t fallback);
  /// An angle given as key_deg or key_rad (exactly one); returns radians.
  std::optional<double> angle(const std::string& stem, bool required);

  /// Records the required key as missing.
  void missing(const std::string& key, const std::string& rule = "is required");
  /// Reports every key of the mapping that no read touched.
  void done();

  const YAML::Node& self() const noexcept { return node_; }
  IssueLog& log() noexcept { return log_; }
  const std::string& path() const noexcept { return path_; }

 private:
  std::optional<double> parse_number(const YAML::Node& n, const std::string& key);

  YAML::Node node_;
  std::string path_;
  IssueLog& log_;
  std::set<std::string> read_;
  YAML::Mark where_absent_;
  bool valid_ = true;
};

/// Parses text as one strict YAML document (input::parse_strict): every problem becomes an
/// issue located in file_label; throws input::SetupError. A null node for an empty text.
YAML::Node load_document(const std::string& text, const std::string& file_label);

/// Reads file (a regular file of at most input::kMaxYamlBytes) and parses it as load_document()
/// does; a file that cannot be read throws input::SetupError at line 0.
YAML::Node load_document_file(const std::filesystem::path& file);

/// Text of a node for messages: its scalar, or "<map>"/"<sequence>".
std::string node_text(const YAML::Node& node);

}  // namespace wheeltwin::scenario
