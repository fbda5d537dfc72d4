// A computation that did not go through on valid input: a run diverged, Newton found no steady
// state, the vehicle no curving equilibrium. The message says where and what to try. The solvers'
// own errors derive from it (simulation::DivergenceError, simulation::SteadyStateError,
// vehicle::CurvingError); the command line exits 5 on it. Bad input is InputError
// (model/io/input_error.hpp, which also states the rule for the other exceptions).
//
//   throw simulation::SteadyStateError("no steady state after 40 Newton iterations: ...; try ...");
#pragma once

#include <stdexcept>

namespace railvv {

class ComputationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace railvv
