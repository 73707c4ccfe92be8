// The `wheeltwin` subcommands. Each add_* registers its options on the app and returns the
// code to run once parsing succeeded. Exit codes: see exit_codes.hpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace wheeltwin::cli {

using Action = std::function<int()>;

Action add_run(CLI::App& app);
Action add_validate(CLI::App& app);
Action add_batch(CLI::App& app);
Action add_merge(CLI::App& app);
Action add_compare(CLI::App& app);
Action add_tune(CLI::App& app);
Action add_controllers(CLI::App& app);
Action add_render(CLI::App& app);
Action add_mesh(CLI::App& app);
Action add_plan(CLI::App& app);
Action add_log(CLI::App& app);
Action add_replay(CLI::App& app);
Action add_stability(CLI::App& app);
Action add_envelope(CLI::App& app);

}  // namespace wheeltwin::cli
