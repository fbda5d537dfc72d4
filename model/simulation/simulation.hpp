// One coupled run: integrates the CoupledModel from a starting state over the run's duration and
// records the outputs of docs/conventions.md#signals as Signals (forces the wheel exerts on the
// rail, per wheel: vertical positive downwards, lateral towards the outside of the curve,
// longitudinal along the direction of travel).
//
//   CoupledModel model = CoupledModel::build(scenario, cache_dir);
//   SimulationResult r = simulate(model, model.initial_state(), {}, [](double f) { ... });
//   r.signals.write_csv(out / "forces.csv");
//
// Channels, for w in {outer, inner}: w_vertical_N, w_lateral_N, w_longitudinal_N,
// w_normal_1_N .. w_normal_3_N (the potential contact points of the table), w_creepage_x_1,
// w_creepage_y_1, w_spin_creepage_1_per_m (of the primary point), w_contact_lateral_m (the table's
// lateral input), w_penetration_m (primary point), w_wheel_vertical_m and w_rail_vertical_m (at
// the primary contact, +Z_T), plus wheelset_lateral_m and wheelset_yaw_rad.
#pragma once

#include <functional>

#include "model/simulation/central_difference.hpp"
#include "model/simulation/coupled_model.hpp"
#include "model/simulation/fast_integrator.hpp"
#include "model/simulation/signals.hpp"

namespace railvv::simulation {

struct SimulationOptions {
  std::optional<double> time_step_s;  // empty: the run's, else default_time_step_s() / fast_time_step_s(), shortened to divide the output step
  std::optional<Integrator> integrator;  // empty: the run's
  std::optional<double> output_step_s;   // empty: the run's
  bool phase_timing = false;  // the fast path's split of its steps (SimulationResult::timing), at 16 clock reads a step
  std::string summary() const;
};

struct SimulationResult {
  Signals signals;
  double time_step_s = 0.0;
  long steps = 0;
  double setup_s = 0.0;  // wall seconds building the integrator (the fast path's exact steps)
  double wall_s = 0.0;   // wall seconds stepping (and recording the outputs), after the set-up
  std::optional<StepTiming> timing;  // the fast path's split of the stepping wall time, with phase_timing
  double real_time_factor() const;  // simulated seconds per stepping wall second
  std::string summary() const;
};

// The step that accuracy, not stability, sets: an eighth of the stability limit (about 5 us on the
// paper's model). At half the limit the wheel-flat peak is 4 % low; from the deck's step (4 us,
// this one divided into the 20 us output step) to its half the peak changes by 0.004 %, observed
// order 2.0 (verification/simulation/time-step; steps that do not divide the output step sample
// the peak at other instants, which once read as a 0.5 % change).
double default_time_step_s(const CoupledModel& model);
// The fast path's step (FastIntegrator): three times the reference's default (about 13.9 us on
// the paper's model, 3/8 of the explicit stability limit), the largest whole multiple at which the
// fast path stays within its agreement target (docs/modelling.md#fast-path: 0.5 % on peaks and
// 1 % RMS) of the reference run at a quarter
// of its default step on the full tangent wheel flat (0.2 s; longitudinal force RMS 0.69 %) and
// the curve wheel flat (vertical, lateral, longitudinal, both wheels). The error is second order
// in the step: on the curve wheel flat's impact (0.07 s) the worst RMS difference is 0.33 / 0.59 /
// 0.98 / 1.64 % at 3 / 4 / 5 / 6 times (`railvv perf --only 'fast-path/*'` prints the trade-off);
// over the whole tangent run four times exceeds 1 % on the longitudinal force (the creep damping
// on the wheel's spin, stepped by the trapezoid of the linearly implicit contact); at eight times
// the lateral force departs; the run stays stable to sixteen times.
double fast_time_step_s(const CoupledModel& model);

// The step simulate() takes with these options: the given one (options, else the deck's), else the
// integrator's default shortened to divide the output step.
double run_time_step_s(const CoupledModel& model, const SimulationOptions& options = {});

SimulationResult simulate(const CoupledModel& model, CoupledState initial, const SimulationOptions& options = {},
                          const std::function<void(double)>& progress = [](double) {});

}  // namespace railvv::simulation
