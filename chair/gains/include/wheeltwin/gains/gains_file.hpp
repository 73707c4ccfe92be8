// The one gains format of the project, read and written by the twin (`wheeltwin tune`,
// scenarios' controller.gains) and by the chair's runtime (`wheeltwin-controller --gains`,
// the configuration's controller.gains):
//
//   law: backstepping_slip       # the law the gains belong to (control::law_names())
//   gains:                       # the law's GainSpec names, each value in its range
//     k_x: 1.5
//
// Links yaml-cpp and the controller library only: never MuJoCo, so the runtime can use it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::gains {

/// One gain, by its GainSpec name.
struct GainValue {
  std::string name;
  double value = 0.0;
};

/// A gains document: the law it belongs to and its values, in file order.
struct GainsDocument {
  std::string file;  ///< Label used in messages (the path as given).
  std::string law;
  int law_line = 0;    ///< Position of the law's value (1-based; 0 when unknown).
  int law_column = 0;  ///< Column of the law's value.
  std::vector<GainValue> gains;
  std::string text;  ///< The document as read (recorded in flight logs).
};

/// Largest gains file accepted, in bytes (a gains file has a few dozen lines).
inline constexpr std::uintmax_t kMaxGainsFileBytes = 1u << 20;

/// Reads node, a mapping of gain name to number for law, into out (file order). Keys that are
/// not a gain of law, repeated keys, non-numbers, non-finite and out-of-range values are
/// returned as issues (named key_path.name, their file left empty for the caller to name); an
/// unknown law is one issue.
std::vector<input::Issue> read_gain_mapping(const YAML::Node& node, const std::string& law,
                                            const std::string& key_path,
                                            std::vector<GainValue>* out);

/// Parses a gains document (file names it in messages). Throws input::SetupError.
GainsDocument parse_gains_document(const std::string& text, const std::string& file);

/// Reads and parses the gains file at path (a regular file of at most kMaxGainsFileBytes).
/// Throws input::SetupError.
GainsDocument load_gains_file(const std::filesystem::path& path);

/// Throws input::SetupError located at doc's law when it is not law; context says where law
/// comes from (e.g. "the scenario's controller.type").
void require_law(const GainsDocument& doc, const std::string& law, const std::string& context);

/// The text of a gains document for law; comment (may be empty, may hold several lines)
/// goes first as "# " lines. Values are written losslessly.
std::string format_gains_document(const std::string& law, std::span<const GainValue> gains,
                                  const std::string& comment);

}  // namespace wheeltwin::gains
