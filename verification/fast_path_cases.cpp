#include "verification/fast_path_cases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/agreement.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::verification {

namespace {

// One deck by both paths from the same steady state: the reference at a quarter of its default
// step (where its contact forces have converged; at the default step its tangent-track lateral
// force is still ~100 % RMS from the converged run), the fast path at its own step (four times the
// reference's default), sampled on a common time base of whole fast steps.
struct PairOfRuns {
  simulation::SimulationResult reference, fast;
};

PairOfRuns run_both(const harness::CaseContext& ctx, const std::string& deck_name, double progress_from, double progress_to) {
  const simulation::Scenario s = deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases" / deck_name));
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  simulation::SimulationOptions ref_options, fast_options;
  ref_options.integrator = simulation::Integrator::reference;
  fast_options.integrator = simulation::Integrator::fast;
  const double h_fast = simulation::fast_time_step_s(model);
  ref_options.time_step_s = 0.25 * simulation::default_time_step_s(model);
  fast_options.time_step_s = h_fast;
  ref_options.output_step_s = fast_options.output_step_s = h_fast * std::max(1.0, std::round(s.run.output_step_s / h_fast));
  PairOfRuns r;
  r.reference = simulation::simulate(model, ss.state, ref_options,
                                     [&](double f) { ctx.progress(progress_from + 0.95 * f * (progress_to - progress_from)); });
  r.fast = simulation::simulate(model, ss.state, fast_options);
  ctx.progress(progress_to);
  return r;
}

harness::Figure impact_figure(const std::string& name, const std::string& title, const PairOfRuns& r, double from_s, double to_s) {
  harness::Figure fig;
  fig.name = name;
  fig.title = title;
  fig.x_label = "t [s]";
  fig.y_label = "outer vertical contact force [kN]";
  for (const auto* run : {&r.reference, &r.fast}) {
    harness::Series series{run == &r.reference ? "reference (h/4)" : "fast (4 h)", {}, {}, harness::Series::Style::lines};
    for (std::size_t i = 0; i < run->signals.samples(); ++i) {
      if (run->signals.time_s()[i] > from_s && run->signals.time_s()[i] < to_s) {
        series.x.push_back(run->signals.time_s()[i]);
        series.y.push_back(1e-3 * run->signals["outer_vertical_N"][i]);
      }
    }
    fig.series.push_back(std::move(series));
  }
  return fig;
}

harness::Outcome fast_path_agreement(const harness::CaseContext& ctx) {
  // The tangent and the curve wheel flat (validation/cases/*-wheel-flat.toml, flexible wheelset,
  // full track): per contact force, the peak difference and the RMS difference of the fast path
  // from the reference, both computed here.
  harness::Outcome out;
  const std::array<std::string, 2> decks{"tangent", "curve"};
  for (int d = 0; d < 2; ++d) {
    const PairOfRuns r = run_both(ctx, decks[d] + "-wheel-flat.toml", 0.5 * d, 0.5 * (d + 1));
    for (const char* wheel : {"outer", "inner"}) {
      for (const char* force : {"vertical", "lateral", "longitudinal"}) {
        const std::string ch = std::string(wheel) + "_" + force + "_N", q = decks[d] + "_" + wheel + "_" + force;
        const simulation::ChannelAgreement a = simulation::agreement(r.reference.signals, r.fast.signals, ch);
        out.measure(q + "_peak_difference_rel", a.peak_relative);
        out.measure(q + "_rms_difference_rel", a.rms_relative);
        out.note(decks[d] + ": " + a.summary());
      }
    }
    out.report(decks[d] + "_reference_time_step_s", r.reference.time_step_s, "s");
    out.report(decks[d] + "_fast_time_step_s", r.fast.time_step_s, "s");
    out.report(decks[d] + "_fast_real_time_factor", r.fast.real_time_factor(), "x");
    out.note(decks[d] + " reference: " + r.reference.summary());
    out.note(decks[d] + " fast: " + r.fast.summary() + "; " + r.fast.timing->summary(r.fast.steps));
    out.add_figure(d == 0 ? impact_figure("flat_impact_fast_vs_reference", "Wheel-flat impact on tangent track: fast and reference integration", r, 0.030, 0.045)
                          : impact_figure("curve_flat_impact_fast_vs_reference", "Wheel-flat impact in the curve: fast and reference integration", r, 0.0, 0.07));
  }
  return out;
}

}  // namespace

void add_fast_path_cases(harness::CaseRegistry& registry) {
  registry.add({"verification/simulation/fast-path-agreement",
                "Fast integration path against the reference path on the wheel-flat impact (peaks, RMS difference)",
                harness::CaseKind::verification, false, fast_path_agreement});
}

}  // namespace railvv::verification
