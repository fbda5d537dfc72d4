// Bad input, the base of every reader's error, and the rule that tells it from the other failures
// (harness/exit_codes.hpp maps them to exit codes).
//
// InputError: what railvv was given is not what it expects: a deck, a data file, a reference
// table, a results.json or baseline, an output path. The message names the file, the line or key,
// and what was expected. Every reader's own error type derives from it (deck::DeckError,
// geometry::ProfileError, references::ReferenceError, ...), so a caller that knows the reader
// catches that type, and the command line catches this one.
//
// ComputationError (model/io/computation_error.hpp) is the other failure a user can act on:
// valid input on which the computation did not go through.
//
// The rule for everything else. A precondition of a model function (std::invalid_argument and the
// other std::logic_error) is the caller's to meet: where a command passes user values straight to
// a model function that is the one checking them, the command catches it and throws an InputError
// naming the deck. A plain std::runtime_error that reaches the command line was classified by
// nobody, so it is reported as an internal error (a bug in railvv) with its message: a reader that
// rejects bad input throws an InputError, never a bare std::runtime_error.
//
//   throw InputError(file.string(), "line 12", "a number in column 'f_Hz'");
//   throw deck::DeckError(where + ": key 'track.sleepers': expected ...");   // preformatted
//   catch (const InputError& e) { ... e.file(), e.location(), e.expected() ... }
//
// Both live in namespace railvv, not railvv::io: the readers use the CSV parser's global
// namespace `io`, which a railvv::io seen from their headers would hide.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace railvv {

class InputError : public std::runtime_error {
 public:
  // A message that already names the file, line or key and what was expected (the readers build
  // "file:line:col: key 'k': ..." themselves); file(), location() and expected() are then empty.
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // "FILE: LOCATION: EXPECTED", an empty location left out.
  InputError(std::string file, std::string location, std::string expected)
      : std::runtime_error(format(file, location, expected)),
        file_(std::move(file)),
        location_(std::move(location)),
        expected_(std::move(expected)) {}

  const std::string& file() const { return file_; }
  const std::string& location() const { return location_; }  // "line 12", "track.sleepers", ...
  const std::string& expected() const { return expected_; }

 private:
  static std::string format(const std::string& file, const std::string& location, const std::string& expected) {
    return file + (location.empty() ? "" : ": " + location) + ": " + expected;
  }
  std::string file_;
  std::string location_;
  std::string expected_;
};

}  // namespace railvv
