// libFuzzer target: the runtime configuration loader. Any input must either load or throw
// input::SetupError (with a file:line:column position); anything else escaping is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "wheeltwin/runtime/runtime_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wheeltwin::runtime::parse_config(text, "fuzz.yaml");
  } catch (const wheeltwin::input::SetupError& e) {
    if (std::string(e.what()).rfind("fuzz.yaml:", 0) != 0) std::abort();
  }
  return 0;
}
