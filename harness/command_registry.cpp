#include "harness/command_registry.hpp"

#include <CLI/CLI.hpp>

#include <stdexcept>

#include "harness/commands.hpp"

namespace railvv::harness {

namespace {

using AddCommand = void (*)(CLI::App& app, int argc, char** argv);

// The one list of the commands, in the order of `railvv --help`.
constexpr AddCommand kCommands[] = {
    [](CLI::App& app, int, char**) { add_list_command(app); },
    [](CLI::App& app, int, char**) { add_bench_command(app); },
    [](CLI::App& app, int, char**) { add_export_command(app); },
    [](CLI::App& app, int, char**) { add_perf_command(app); },
    [](CLI::App& app, int, char**) { add_contact_table_command(app); },
    [](CLI::App& app, int, char**) { add_receptance_command(app); },
    [](CLI::App& app, int, char**) { add_simulate_command(app); },
    [](CLI::App& app, int, char**) { add_spectrum_command(app); },
    [](CLI::App& app, int, char**) { add_modes_command(app); },
    [](CLI::App& app, int, char**) { add_calibrate_command(app); },
    [](CLI::App& app, int, char**) { add_curving_command(app); },
    add_sweep_command,
    add_consistent_reading_command,
};

}  // namespace

std::vector<RegisteredCommand> add_all_commands(CLI::App& app, int argc, char** argv) {
  std::vector<RegisteredCommand> commands;
  for (const AddCommand add : kCommands) {
    const std::size_t before = app.get_subcommands([](CLI::App*) { return true; }).size();
    add(app, argc, argv);
    const std::vector<CLI::App*> all = app.get_subcommands([](CLI::App*) { return true; });
    if (all.size() != before + 1) {
      throw std::logic_error("command registry: a command added " + std::to_string(all.size() - before) +
                             " subcommands, not one");
    }
    commands.push_back({all.back()->get_name(), all.back()->get_description()});
  }
  return commands;
}

std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace railvv::harness
