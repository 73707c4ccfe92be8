// libFuzzer target: the scenario loader. Any input must either load or throw input::SetupError
// whose every issue is located (line >= 1); anything else escaping, a crash or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wheeltwin::scenario::parse_scenario(text, "fuzz.yaml", std::filesystem::current_path());
  } catch (const wheeltwin::input::SetupError& e) {
    for (const wheeltwin::input::Issue& i : e.issues()) {
      if (i.line < 1) std::abort();
    }
  }
  return 0;
}
