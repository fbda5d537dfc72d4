// How `railvv` ends: its exit codes, the error a command throws for a bad command line, and the
// mapping from what a command threw to the code and the message the user sees. The README's
// table of exit codes lists these; model/io/input_error.hpp states which failure is which.
//
//   throw UsageError("--only 'x*' matches no case (railvv list shows the ids)");   // exit 3
//   throw CLI::RuntimeError(exit_code::check_failed);   // results already printed: exit 1
//   catch (const std::exception& e) { return report_failure(e, std::cerr, context); }   // main.cpp
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>

namespace railvv::harness {

namespace exit_code {
inline constexpr int success = 0;             // every check passed (and --help)
inline constexpr int check_failed = 1;        // a check failed, a case or sweep point errored, a regression
inline constexpr int bad_input = 2;           // InputError: a deck, data file, reference, results, baseline
inline constexpr int usage = 3;               // the command line: an unknown option, no subcommand, a glob matching nothing
inline constexpr int internal = 4;            // a bug: std::logic_error, a failed invariant, anything unexpected
inline constexpr int computation_failed = 5;  // ComputationError: a run diverged, no steady state or equilibrium
}  // namespace exit_code

// A command line that cannot be run: an option's value or a combination of options (what CLI11
// itself cannot check). The message names the option and what was expected.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The exit code of a command that threw `e`.
int exit_code_for(const std::exception& e);

// Prints the message of `e` for its kind on `err` ("railvv: ..."; an internal error says it is a
// bug and adds `context`, the version and the command line, for the report) and returns its exit
// code.
int report_failure(const std::exception& e, std::ostream& err, const std::string& context);

}  // namespace railvv::harness
