// A temporary file that removes itself: where a child process's output goes until an error
// message quotes it.
#pragma once

#include <filesystem>
#include <string>

namespace wheeltwin::common {

/// A file created under the system's temporary folder with a unique name; removed with the
/// object.
class TempFile {
 public:
  TempFile() = default;
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  /// Creates the file, named prefix + a unique suffix. Returns false (and sets error) when it
  /// cannot be created.
  bool create(const std::string& prefix, std::string& error);
  /// The file's path; empty before create.
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

/// The last max_lines non-empty lines of a text file joined by " | " ("" when unreadable), for
/// error messages.
std::string tail_lines(const std::filesystem::path& file, int max_lines);

}  // namespace wheeltwin::common
