// wheeltwin: the digital twin's command line. Subcommands are thin: they parse options and
// call the library layers.
#include <iostream>
#include <map>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/model/mujoco_handlers.hpp"

int main(int argc, char** argv) {
  using namespace wheeltwin::cli;
  // no MuJoCo path may wait on stdin or exit: its errors become exceptions
  wheeltwin::model::install_mujoco_handlers();
  CLI::App app{"wheeltwin: digital twin of a power wheelchair (MuJoCo + LuGre tyres)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "wheeltwin 0.1.0");
  std::map<std::string, Action> actions;
  actions["run"] = add_run(app);
  actions["validate"] = add_validate(app);
  actions["batch"] = add_batch(app);
  actions["merge"] = add_merge(app);
  actions["compare"] = add_compare(app);
  actions["tune"] = add_tune(app);
  actions["controllers"] = add_controllers(app);
  actions["render"] = add_render(app);
  actions["mesh"] = add_mesh(app);
  actions["plan"] = add_plan(app);
  actions["log"] = add_log(app);
  actions["replay"] = add_replay(app);
  actions["stability"] = add_stability(app);
  actions["envelope"] = add_envelope(app);
  // every --help ends with the exit codes
  const std::string codes =
      "Exit codes: 0 ok (every run ok, every expectation met); 1 a run failed or missed an "
      "expectation (outputs written); 2 bad command line or input file; 3 I/O or internal "
      "error; 4 batch interrupted or merge incomplete. Per command: docs/gains-and-cli.md";
  app.footer(codes);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) sub->footer(codes);
  // a first word that is no option and no command: name it (CLI11 would say a subcommand is
  // required)
  if (argc > 1 && argv[1][0] != '-' && actions.count(argv[1]) == 0) {
    std::string names;
    for (const auto& [name, action] : actions) names += (names.empty() ? "" : ", ") + name;
    std::cerr << "wheeltwin: unknown command '" << argv[1] << "' (commands: " << names
              << "; wheeltwin --help)\n";
    return kExitInvalidInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInvalidInput;
  }
  for (CLI::App* sub : app.get_subcommands()) {
    try {
      return actions.at(sub->get_name())();
    } catch (const std::bad_alloc&) {
      // named with the inputs the command was given (its positional arguments)
      std::string inputs;
      for (const CLI::Option* opt : sub->get_options()) {
        if (!opt->get_positional()) continue;
        for (const std::string& v : opt->results()) inputs += " " + v;
      }
      std::cerr << "wheeltwin " << sub->get_name() << inputs
                << ": out of memory (an input asks for more than this machine holds; see "
                   "docs/robustness.md for the caps)\n";
      return kExitInternal;
    } catch (const std::exception& e) {
      std::cerr << "wheeltwin " << sub->get_name() << ": " << e.what() << '\n';
      return kExitInternal;
    }
  }
  return kExitInvalidInput;
}
