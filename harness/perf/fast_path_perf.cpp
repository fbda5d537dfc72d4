// `railvv perf --only 'fast-path/*'`: the fast integration path ([run] integrator = "fast") and
// the reference path side by side on the paper's full model (issue 9): real-time factor, time per
// step split into contact / wheelset / track, the speed-up, and the agreement of the two on the
// tangent-track wheel flat (validation/cases/tangent-wheel-flat.toml, shortened to the impact).
//
// The reference path's split is by subtraction at the run's final state: the track is
// TrackDynamics::rates, the wheelset the products with eq. (26)'s matrices, the contact the rest of
// CoupledModel::evaluate; the integrator's own update is what the step costs beyond evaluate.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "harness/perf.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/agreement.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::harness {

namespace {

// The wheel-flat impact is at t ~ 0.036 s; the runs stop shortly after it.
constexpr double kDuration_s = 0.045;

struct ReferenceSplit {
  double contact_us = 0.0, wheelset_us = 0.0, track_us = 0.0, update_us = 0.0;
};

ReferenceSplit reference_split(const simulation::CoupledModel& model, simulation::CoupledState state, double per_step_us) {
  simulation::Evaluation e;
  const int repeats = 200;
  const double evaluate_s = time_best_of(3, [&] {
    for (int i = 0; i < repeats; ++i) model.evaluate(state, e);
  }) / repeats;
  std::array<Eigen::VectorXd, 2> Q;
  for (int j = 0; j < 2; ++j) Q[j] = Eigen::VectorXd::Zero(state.track.q[j].size());
  const double track_s = time_best_of(3, [&] {
    for (int i = 0; i < repeats; ++i) e.track = model.track_dynamics().rates(state.track, Q);
  }) / repeats;
  Eigen::VectorXd qdd;
  const double wheelset_s = time_best_of(3, [&] {
    for (int i = 0; i < repeats; ++i) qdd = model.inertial_force() - model.damping() * state.qd - model.stiffness() * state.q;
  }) / repeats;
  ReferenceSplit r;
  r.track_us = 1e6 * track_s;
  r.wheelset_us = 1e6 * wheelset_s;
  r.contact_us = 1e6 * (evaluate_s - track_s - wheelset_s);
  r.update_us = per_step_us - 1e6 * evaluate_s;
  return r;
}

std::string modes_note(const simulation::CoupledModel& model) {
  return std::to_string(model.wheelset_modes()) + " wheelset modes, " +
         std::to_string(model.track().rail(track::Side::outer).mode_count()) + " + " +
         std::to_string(model.track().rail(track::Side::inner).mode_count()) + " rail modes, " +
         std::to_string(model.track().sleepers()) + " sleepers";
}

PerfResult side_by_side(const PerfContext& ctx, bool rigid) {
  simulation::Scenario s = deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases/tangent-wheel-flat.toml"));
  s.wheelset.rigid = rigid;
  s.run.duration_s = kDuration_s;
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState steady = simulation::solve_steady_state(model);
  // Both at the fast path's step, where they agree to round-off of the schemes (at the
  // reference's default step, twice as long, each is about 0.5 % from the converged peak).
  const double h_fast = simulation::fast_time_step_s(model), h_ref = h_fast;
  // Samples on the common time base of both steps.
  simulation::SimulationOptions ref_options, fast_options;
  ref_options.time_step_s = h_ref;
  ref_options.integrator = simulation::Integrator::reference;
  fast_options.time_step_s = h_fast;
  fast_options.integrator = simulation::Integrator::fast;
  ref_options.output_step_s = fast_options.output_step_s = std::max(h_fast, s.run.output_step_s);
  const simulation::SimulationResult ref = simulation::simulate(model, steady.state, ref_options);
  const simulation::SimulationResult fast = simulation::simulate(model, steady.state, fast_options);

  PerfResult out;
  const std::string target_rtf = rigid ? ">= 10 (issue 9)" : ">= 1.0 (issue 9)";
  const double rtf_target = rigid ? 10.0 : 1.0;
  const double ref_step_us = 1e6 * ref.wall_s / ref.steps, fast_step_us = 1e6 * fast.wall_s / fast.steps;
  const ReferenceSplit split = reference_split(model, steady.state, ref_step_us);
  out.figures.push_back({"reference: real-time factor", ref.real_time_factor(), "x", "", std::nullopt});
  out.figures.push_back({"reference: time per step", ref_step_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: contact per step", split.contact_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: wheelset per step", split.wheelset_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: track per step", split.track_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: state update per step", split.update_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: time step", 1e6 * h_ref, "us", "", std::nullopt});
  out.figures.push_back({"reference: steps", static_cast<double>(ref.steps), "-", "", std::nullopt});
  const double fast_rtf = fast.real_time_factor();
  out.figures.push_back({"fast: real-time factor", fast_rtf, "x", target_rtf, fast_rtf >= rtf_target});
  out.figures.push_back({"fast: time per step", fast_step_us, "us", "", std::nullopt});
  const double per = 1e6 / fast.steps;
  out.figures.push_back({"fast: contact per step", fast.timing->contact_s * per, "us", "", std::nullopt});
  out.figures.push_back({"fast: wheelset per step", fast.timing->wheelset_s * per, "us", "", std::nullopt});
  out.figures.push_back({"fast: track per step", fast.timing->track_s * per, "us", "", std::nullopt});
  out.figures.push_back({"fast: time step", 1e6 * h_fast, "us", "", std::nullopt});
  out.figures.push_back({"fast: steps", static_cast<double>(fast.steps), "-", "", std::nullopt});
  const double speed_up = fast_rtf / ref.real_time_factor();
  out.figures.push_back({"speed-up", speed_up, "x", ">= 20 (issue 9)", speed_up >= 20.0});
  for (const char* ch : {"outer_vertical_N", "inner_vertical_N"}) {
    const simulation::ChannelAgreement a = simulation::agreement(ref.signals, fast.signals, ch);
    out.figures.push_back({std::string(ch) + " peak difference", 100.0 * a.peak_relative, "%", "<= 0.5 % (issue 9)", a.peak_relative <= 0.005});
    out.figures.push_back({std::string(ch) + " RMS difference", 100.0 * a.rms_relative, "%", "<= 1 % (issue 9)", a.rms_relative <= 0.01});
    out.notes.push_back(a.summary());
  }
  out.notes.push_back(modes_note(model) + "; tangent-track wheel flat, " + std::to_string(kDuration_s) + " s simulated per path");
  return out;
}

}  // namespace

void add_fast_path_perf(PerfRegistry& registry) {
  registry.add({"fast-path/flexible", "Fast vs reference integration, flexible wheelset, full track, tangent wheel flat (one core)",
                [](const PerfContext& ctx) { return side_by_side(ctx, false); }});
  registry.add({"fast-path/rigid", "Fast vs reference integration, rigid wheelset, full track, tangent wheel flat (one core)",
                [](const PerfContext& ctx) { return side_by_side(ctx, true); }});
}

}  // namespace railvv::harness
