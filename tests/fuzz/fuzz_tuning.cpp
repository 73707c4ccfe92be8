// libFuzzer target: the tuning-file loader. The input is written as a tuning file beside the
// bundled tuning set (so that its scenario references resolve) and loaded; it must load or
// throw input::SetupError whose every issue is located (line >= 1).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/tune/tune_spec.hpp"

namespace {

// a scratch folder holding a link to the bundled tuning sets
std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("wheeltwin_fuzz_tuning_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::error_code ec;
    std::filesystem::create_directory_symlink(WHEELTWIN_SOURCE_DIR "/scenarios/tuning/sets",
                                              d / "sets", ec);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = scratch() / "tuning.yaml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)wheeltwin::tune::load_tune_spec(file);
  } catch (const wheeltwin::input::SetupError& e) {
    for (const wheeltwin::input::Issue& i : e.issues()) {
      if (i.line < 1) std::abort();
    }
  }
  return 0;
}
