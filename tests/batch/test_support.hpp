// Helpers of the batch tests: scenario files written into a fresh temporary folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace wheeltwin::batch::testing {

/// A fresh, empty folder under the system temporary folder, named after the test.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("wheeltwin_batch_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes text to dir/name and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

/// A short, valid straight-line scenario (0.5 s, oracle state); extra is appended.
inline std::string straight_scenario(const std::string& extra = "", double duration_s = 0.5) {
  return "name: straight\nduration_s: " + std::to_string(duration_s) +
         "\ninitial_pose: {x_m: 0, y_m: 0.02, heading_deg: 0}\n"
         "reference: {type: constant, v_mps: 0.3, w_radps: 0.0, start: {x_m: 0, y_m: 0, "
         "heading_deg: 0}}\n"
         "controller:\n  type: kanayama\n  state_source: oracle\n"
         "road:\n  friction: 0.8\n" +
         extra;
}

}  // namespace wheeltwin::batch::testing
