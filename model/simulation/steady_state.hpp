// The steady state of the coupled system in the moving frame (Section 2.2 of the paper;
// docs/modelling.md#steady-state-first): the wheelset's modal coordinates under gravity, the
// frame's inertial loads, the boundary forces and the contact forces, with the track statically
// deflected under those contact forces and every acceleration zero. Every run starts from it, so
// that no start-up transient of the wheelset or the track reaches a checked window.
//
//   SteadyState ss = solve_steady_state(model);   // throws SteadyStateError with a diagnostic
//   SimulationResult r = simulate(model, ss.state);
//
// Unknowns: the wheelset's modal coordinates, except that the spin-rotation mode (free: nothing
// but creep restrains it) carries a steady rate instead of a position, the rolling speed's
// adjustment that balances the longitudinal creep moments; and the forces on the two rails.
// Newton's method with a finite-difference Jacobian solves the rigid-body modes and rail forces
// together; the elastic modes, linear but for the contact forces, follow by the exact solve of
// their linear part, alternating until the whole residual vanishes.
#pragma once

#include <stdexcept>
#include <string>

#include "model/io/computation_error.hpp"
#include "model/simulation/coupled_model.hpp"

namespace railvv::simulation {

class SteadyStateError : public ComputationError {
 public:
  using ComputationError::ComputationError;
};

struct SteadyState;

struct SteadyStateOptions {
  double force_tolerance_N = 1e-3;  // residual of every equation, as a force
  // A nearby solution (e.g. under slightly different boundary forces) to start Newton from;
  // null: start from the wheelset lowered onto undeformed rails by the Hertz approach.
  const SteadyState* warm_start = nullptr;
  int max_newton_iterations = 40;
  int max_outer_iterations = 40;
  std::string summary() const;
};

struct SteadyState {
  CoupledState state;
  Evaluation evaluation;
  double spin_rate_rad_s = 0.0;  // the spin mode's steady rate (its modal coordinate's rate)
  int newton_iterations = 0;
  int outer_iterations = 0;
  double residual_N = 0.0;
  std::string summary() const;
};

SteadyState solve_steady_state(const CoupledModel& model, const SteadyStateOptions& options = {});

}  // namespace railvv::simulation
