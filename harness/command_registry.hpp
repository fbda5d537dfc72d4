// The subcommands of `railvv`, listed once (command_registry.cpp): main adds them all from here,
// and `railvv --help` and the README's "## Commands" table (checked by tests/test_cli.cpp) follow
// the same list. A command's own file (harness/commands/) names it and says what it is for.
//
//   CLI::App app{"railvv: ..."};
//   for (const RegisteredCommand& c : add_all_commands(app, argc, argv)) std::cout << c.name << ": " << c.purpose;
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace railvv::harness {

struct RegisteredCommand {
  std::string name;     // the subcommand: `railvv NAME`
  std::string purpose;  // its one-line description, as `railvv --help` shows it
};

// Adds every command to `app`, in the order `railvv --help` lists them; argc and argv are the
// command line as typed, which some commands record. A command that does not add exactly one
// subcommand is a bug (std::logic_error).
std::vector<RegisteredCommand> add_all_commands(CLI::App& app, int argc, char** argv);

}  // namespace railvv::harness
