// Outcome of a rendering call: success, or an error text that names the file or option.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wheeltwin::render {

/// Outcome of a rendering or figure call. `ok` is false when the call failed; `error` then
/// says what failed and why (file, option, exit status, the encoder's last stderr lines).
/// `files` lists what was written, `note` carries non-fatal remarks (e.g. a PNG fallback).
struct Result {
  bool ok = true;
  std::string error;
  std::string note;
  std::vector<std::filesystem::path> files;

  static Result failure(std::string text) {
    Result r;
    r.ok = false;
    r.error = std::move(text);
    return r;
  }
  explicit operator bool() const { return ok; }
};

}  // namespace wheeltwin::render
