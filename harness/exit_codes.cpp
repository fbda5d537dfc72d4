#include "harness/exit_codes.hpp"

#include <ostream>

#include "model/io/computation_error.hpp"
#include "model/io/input_error.hpp"

namespace railvv::harness {

int exit_code_for(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return exit_code::bad_input;
  if (dynamic_cast<const UsageError*>(&e)) return exit_code::usage;
  if (dynamic_cast<const ComputationError*>(&e)) return exit_code::computation_failed;
  // std::logic_error, and a std::runtime_error that no reader classified (model/io/input_error.hpp).
  return exit_code::internal;
}

int report_failure(const std::exception& e, std::ostream& err, const std::string& context) {
  const int code = exit_code_for(e);
  switch (code) {
    case exit_code::usage:
      err << "railvv: " << e.what() << "\nrun `railvv --help` (or `railvv COMMAND --help`) for the options\n";
      break;
    case exit_code::computation_failed:
      err << "railvv: the computation did not go through: " << e.what() << "\n";
      break;
    case exit_code::internal:
      err << "railvv: internal error (a bug in railvv, please report it with the command line and deck): " << e.what()
          << "\n  " << context << "\n";
      break;
    default:
      err << "railvv: " << e.what() << "\n";
  }
  return code;
}

}  // namespace railvv::harness
