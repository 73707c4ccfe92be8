#include <cstdio>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/control/tracking_law.hpp"

namespace wheeltwin::cli {

Action add_controllers(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "controllers",
      "List the controller library's laws and their gains (name, default, range, unit)");
  auto only = std::make_shared<std::string>();
  cmd->add_option("LAW", *only, "Show only this law");
  return [only] {
    int shown = 0;
    for (const char* name : control::law_names()) {
      if (!only->empty() && *only != name) continue;
      const auto law = control::make_law(name);
      std::printf("%s%s\n", name,
                  law->needs_friction_state() ? "  (uses bristle states, loads, theta)" : "");
      for (const control::GainSpec& g : law->gain_specs()) {
        std::printf("  %-16s %12g  [%g, %g] %-10s %s\n", g.name, g.default_value, g.min_value,
                    g.max_value, g.unit, g.description);
      }
      ++shown;
    }
    if (shown == 0) {
      std::fprintf(stderr, "no controller named '%s'\n", only->c_str());
      return kExitInvalidInput;
    }
    return kExitOk;
  };
}

}  // namespace wheeltwin::cli
