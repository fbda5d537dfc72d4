// What simulate() asks of an integrator of the coupled model (CoupledModel), as a C++20 concept
// that both paths model: CentralDifference (the reference path) and FastIntegrator (the fast
// path). Each header asserts its integrator models it, so a missing or changed member fails to
// compile where the integrator is declared, not inside simulate().
//
//   template <CoupledIntegrator I> void run(const CoupledModel& model, double h, CoupledState s) {
//     I integ(model, h, std::move(s));
//     integ.step();                                // DivergenceError when the run diverges
//     record(integ.state_for_outputs(), integ.evaluation());
//     std::optional<StepTiming> split = integ.timing();   // empty where the path keeps none
//   }
//
// state() is the whole state; it need not be const: the fast path brings its rails' and
// sleepers' coordinates up to date there, work its steps defer. state_for_outputs() is what
// simulate()'s outputs read, which may leave those out, and is const.
#pragma once

#include <concepts>
#include <optional>
#include <string>

#include "model/simulation/coupled_model.hpp"

namespace railvv::simulation {

// Wall seconds spent per part since the integrator was built (the fast path's, where its options
// ask for it: FastIntegratorOptions::phase_timing).
struct StepTiming {
  double contact_s = 0.0;   // the contact forces and their implicit step
  double wheelset_s = 0.0;  // seats, off-diagonal eq. (26), the wheelset's exact step
  double track_s = 0.0;     // the rails' passes (their step, their sums at the contacts, their
                            // loads), the support forces (Bloch) and the sleepers' step
  double rails_s = 0.0;     // of track_s, the rails' passes over their modes alone (FastRail::sample):
                            // the part of a step that no choice of support or contact solve removes
  std::string summary(long steps) const;
};

template <class I>
concept CoupledIntegrator = std::constructible_from<I, const CoupledModel&, double, CoupledState> && requires(I integ, const I& c) {
  integ.step();
  { integ.state() } -> std::same_as<const CoupledState&>;
  { c.state_for_outputs() } -> std::same_as<const CoupledState&>;
  { c.evaluation() } -> std::same_as<const Evaluation&>;
  { c.time_step_s() } -> std::convertible_to<double>;
  { c.steps() } -> std::convertible_to<long>;
  { c.timing() } -> std::convertible_to<std::optional<StepTiming>>;
};

}  // namespace railvv::simulation
