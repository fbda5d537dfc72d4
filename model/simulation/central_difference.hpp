// The time integrator of the coupled system: explicit central differences (Newmark with
// beta = 0, gamma = 1/2) with a velocity predictor for the velocity-dependent forces (damping,
// creep, gyroscopic terms):
//
//   x_{n+1} = x_n + h v_n + h²/2 a_n
//   a_{n+1} = a(x_{n+1}, v_n + h a_n)              one force evaluation per step
//   v_{n+1} = v_n + h/2 (a_n + a_{n+1})
//
// Second order for smooth motion, one contact evaluation per step (the incremental penetration of
// eq. (38) advances once per step, as the paper defines it), stable for h < 2 / omega_max, which
// CoupledModel::stable_time_step_s() bounds.
//
//   CentralDifference integ(model, h, model.initial_state());
//   while (integ.state().t_s < T) integ.step();    // DivergenceError names step, time, state
#pragma once

#include <array>
#include <optional>
#include <stdexcept>

#include "model/io/computation_error.hpp"
#include "model/simulation/coupled_model.hpp"
#include "model/simulation/integrator.hpp"

namespace railvv::simulation {

class DivergenceError : public ComputationError {
 public:
  using ComputationError::ComputationError;
};

// Throws DivergenceError naming the step, time and what is not finite in the state or the
// evaluation's contact forces (both integrators' check after every step).
void check_finite(const CoupledState& state, const Evaluation& evaluation, long steps, double time_step_s);

class CentralDifference {
 public:
  // Throws std::invalid_argument when h exceeds the stability limit of the model.
  CentralDifference(const CoupledModel& model, double time_step_s, CoupledState initial);

  void step();
  const CoupledState& state() const { return state_; }
  const CoupledState& state_for_outputs() const { return state_; }
  const Evaluation& evaluation() const { return evaluation_; }
  double time_step_s() const { return h_; }
  long steps() const { return steps_; }
  // The reference path keeps no split of its wall time (the perf's is by subtraction).
  std::optional<StepTiming> timing() const { return std::nullopt; }

 private:
  const CoupledModel& model_;
  double h_;
  CoupledState state_;
  Evaluation evaluation_, next_;
  long steps_ = 0;
  // The step's v_n while v_{n+1} is predicted: kept between steps so that a step allocates nothing.
  Eigen::VectorXd qd_old_;
  std::array<Eigen::VectorXd, 2> rail_qd_old_;
  Eigen::MatrixXd sleeper_rate_old_;
};

static_assert(CoupledIntegrator<CentralDifference>);

}  // namespace railvv::simulation
