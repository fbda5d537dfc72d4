#include "verification/fast_path_cases.hpp"

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/agreement.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::verification {

namespace {

harness::Outcome fast_path_agreement(const harness::CaseContext& ctx) {
  // The tangent-track wheel flat (validation/cases/tangent-wheel-flat.toml, flexible wheelset,
  // full track) from the same steady state by both integrators at the fast path's step (half the
  // reference's default, where the reference's peak has converged to ~0.5 %, verification/
  // simulation/time-step), sampled on the same time base: the fast path's peaks and its RMS
  // difference from the reference, which is computed here.
  const simulation::Scenario s =
      deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases/tangent-wheel-flat.toml"));
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  simulation::SimulationOptions ref_options, fast_options;
  ref_options.integrator = simulation::Integrator::reference;
  fast_options.integrator = simulation::Integrator::fast;
  const double h_fast = simulation::fast_time_step_s(model), h_ref = h_fast;
  ref_options.time_step_s = h_ref;
  fast_options.time_step_s = h_fast;
  ref_options.output_step_s = fast_options.output_step_s = std::max(h_fast, s.run.output_step_s);
  const simulation::SimulationResult ref = simulation::simulate(model, ss.state, ref_options, [&](double f) { ctx.progress(0.9 * f); });
  const simulation::SimulationResult fast = simulation::simulate(model, ss.state, fast_options);
  ctx.progress(1.0);

  harness::Outcome out;
  for (const char* wheel : {"outer", "inner"}) {
    const std::string ch = std::string(wheel) + "_vertical_N";
    const simulation::ChannelAgreement a = simulation::agreement(ref.signals, fast.signals, ch);
    out.measure(std::string(wheel) + "_vertical_peak_difference_rel", a.peak_relative);
    out.measure(std::string(wheel) + "_vertical_rms_difference_rel", a.rms_relative);
    out.report(std::string(wheel) + "_vertical_peak_reference_N", a.reference_peak, "N");
    out.report(std::string(wheel) + "_vertical_peak_fast_N", a.other_peak, "N");
    out.note(a.summary());
  }
  for (const char* ch : {"outer_lateral_N", "outer_longitudinal_N"}) {
    const simulation::ChannelAgreement a = simulation::agreement(ref.signals, fast.signals, ch);
    out.report(std::string(ch) + "_rms_difference_rel", a.rms_relative, "-");
    out.note(a.summary());
  }
  out.report("reference_time_step_s", h_ref, "s");
  out.report("fast_time_step_s", h_fast, "s");
  out.report("reference_real_time_factor", ref.real_time_factor(), "x");
  out.report("fast_real_time_factor", fast.real_time_factor(), "x");
  out.note("reference: " + ref.summary());
  out.note("fast: " + fast.summary() + "; " + fast.timing->summary(fast.steps));

  harness::Figure fig;
  fig.name = "flat_impact_fast_vs_reference";
  fig.title = "Wheel-flat impact on tangent track: fast and reference integration";
  fig.x_label = "t [s]";
  fig.y_label = "outer vertical contact force [kN]";
  for (const auto* r : {&ref, &fast}) {
    harness::Series series{r == &ref ? "reference" : "fast", {}, {}, harness::Series::Style::lines};
    for (std::size_t i = 0; i < r->signals.samples(); ++i) {
      if (r->signals.time_s()[i] > 0.030 && r->signals.time_s()[i] < 0.045) {
        series.x.push_back(r->signals.time_s()[i]);
        series.y.push_back(1e-3 * r->signals["outer_vertical_N"][i]);
      }
    }
    fig.series.push_back(std::move(series));
  }
  out.add_figure(std::move(fig));
  return out;
}

}  // namespace

void add_fast_path_cases(harness::CaseRegistry& registry) {
  registry.add({"verification/simulation/fast-path-agreement",
                "Fast integration path against the reference path on the wheel-flat impact (peaks, RMS difference)",
                harness::CaseKind::verification, false, fast_path_agreement});
}

}  // namespace railvv::verification
