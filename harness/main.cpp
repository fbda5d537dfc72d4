// build/railvv: the command line. Each subcommand lives in harness/commands/, listed once in
// harness/command_registry.cpp; how a run ends is harness/exit_codes.hpp.
#include <CLI/CLI.hpp>

#include <iostream>

#include "harness/command_registry.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "harness/version.hpp"
#include "model/io/atomic_file.hpp"

namespace {

using namespace railvv::harness;

// CLI11's own exit codes (106 for a missing subcommand, ...) say nothing to a user: every parse
// error is a usage error, but help and version, which are not errors.
int parse_error_exit(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all, --version
  if (dynamic_cast<const CLI::RequiredError*>(&e) && app.get_subcommands().empty()) {
    std::cerr << "railvv: no command given; one of:\n" << app.help();
    return exit_code::usage;
  }
  app.exit(e);  // CLI11's message and its hint at --help
  return exit_code::usage;
}

}  // namespace

int main(int argc, char** argv) {
  railvv::io::remove_temporaries_on_signals();  // Ctrl-C leaves no temporary output behind
  const std::string context = std::string("railvv ") + kVersion + ", command line: " + command_line(argc, argv);
  try {
    CLI::App app{"railvv: verification and validation of wheelset-track interaction in curves"};
    app.require_subcommand(1);
    add_all_commands(app, argc, argv);
    try {
      app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
      return e.get_exit_code();  // a command's verdict (a failed check), its results already printed
    } catch (const CLI::ParseError& e) {
      return parse_error_exit(app, e);
    }
  } catch (const std::exception& e) {
    return report_failure(e, std::cerr, context);
  } catch (...) {
    return report_failure(std::runtime_error("an exception that is not a std::exception"), std::cerr, context);
  }
  return exit_code::success;
}
