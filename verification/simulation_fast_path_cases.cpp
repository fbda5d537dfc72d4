// Verification of the fast integration path (docs/modelling.md#fast-path): it follows the reference
// path (the paper-faithful substructured equations with central differences) through the wheel-flat
// impact.
#include "bench/case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#include <string>

#include "bench/number_format.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/agreement.hpp"
#include "model/simulation/scaling.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::verification {

namespace {

// One deck by both paths from the same steady state: the reference at a quarter of its default
// step (where its contact forces have converged; at the default step its tangent-track lateral
// force is still ~100 % RMS from the converged run), the fast path at its own step (three times the
// reference's default), sampled on a common time base of whole fast steps.
struct PairOfRuns {
  simulation::SimulationResult reference, fast;
};

PairOfRuns run_both(const harness::CaseContext& ctx, const std::string& deck_name, double progress_from, double progress_to) {
  simulation::Scenario s = deck::read_scenario(ctx.load_deck("validation/cases/" + deck_name));
  // The steps do not depend on the run's duration; the duration is cut to a whole number of
  // output steps so that both runs end on the same sample.
  const double h_fast = simulation::fast_time_step_s(simulation::CoupledModel::build(s, ctx.cache_dir));
  const double output_step = h_fast * std::max(1.0, std::round(s.run.output_step_s / h_fast));
  s.run.duration_s = output_step * std::floor(s.run.duration_s / output_step);
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  simulation::SimulationOptions ref_options, fast_options;
  ref_options.integrator = simulation::Integrator::reference;
  fast_options.integrator = simulation::Integrator::fast;
  ref_options.time_step_s = 0.25 * simulation::default_time_step_s(model);
  fast_options.time_step_s = h_fast;
  fast_options.phase_timing = true;  // the split in the case's notes
  ref_options.output_step_s = fast_options.output_step_s = output_step;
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
    harness::Series series{run == &r.reference ? "reference (h/4)" : "fast (3 h)", {}, {}, harness::Series::Style::lines};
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
    out.report_timing(decks[d] + "_fast_real_time_factor", r.fast.real_time_factor(), "x");
    out.note(decks[d] + " reference: " + r.reference.summary());
    out.note(decks[d] + " fast: " + r.fast.summary() + "; " + r.fast.timing->summary(r.fast.steps));
    out.add_figure(d == 0 ? impact_figure("flat_impact_fast_vs_reference", "Wheel-flat impact on tangent track: fast and reference integration", r, 0.030, 0.045)
                          : impact_figure("curve_flat_impact_fast_vs_reference", "Wheel-flat impact in the curve: fast and reference integration", r, 0.0, 0.07));
  }
  return out;
}

// d log(cost per step) / d log(size) between the first and last point of one sweep (the rigid
// wheelset, setting 0, left out: it has no flexible modes to scale).
double cost_exponent(const std::vector<simulation::ScalingPoint>& pts, const std::string& parameter, double (*size)(const simulation::ScalingPoint&)) {
  const simulation::ScalingPoint* first = nullptr;
  const simulation::ScalingPoint* last = nullptr;
  for (const auto& p : pts) {
    if (p.parameter != parameter || p.value == 0.0) continue;
    if (!first) first = &p;
    last = &p;
  }
  return std::log(last->us_per_step / first->us_per_step) / std::log(size(*last) / size(*first));
}

harness::Outcome fast_path_scaling(const harness::CaseContext& ctx) {
  const simulation::Scenario s = deck::read_scenario(ctx.load_deck("validation/cases/tangent-wheel-flat.toml"));
  const std::vector<simulation::ScalingPoint> pts = simulation::fast_path_scaling(s, ctx.cache_dir, 0.02);
  ctx.progress(1.0);
  harness::Outcome out;
  harness::Table table{"fast_path_scaling", "Fast path: real-time factor against the model's size (one core, wall clock)",
                       {"sweep", "setting", "wheelset modes", "rail modes", "sleepers", "step [us]", "wall per step [us]",
                        "contact [us]", "wheelset [us]", "track [us]", "real-time factor"},
                       {}};
  for (const auto& p : pts) {
    const double per = 1e6 / p.steps;
    table.rows.push_back({p.parameter, p.parameter == "wheelset modes" && p.value == 0.0 ? "rigid" : harness::format_number(p.value, 5),
                          std::to_string(p.wheelset_modes), std::to_string(p.rail_modes), std::to_string(p.sleepers),
                          harness::format_number(1e6 * p.time_step_s, 3), harness::format_number(p.us_per_step, 3), harness::format_number(p.timing.contact_s * per, 3),
                          harness::format_number(p.timing.wheelset_s * per, 3), harness::format_number(p.timing.track_s * per, 3), harness::format_number(p.real_time_factor, 3)});
    out.note(p.summary());
  }
  out.add_table(std::move(table));
  struct Sweep {
    const char* parameter;
    const char* name;
    const char* x_label;
    double (*x)(const simulation::ScalingPoint&);
  };
  const Sweep sweeps[] = {
      {"wheelset modes", "rtf_vs_wheelset_modes", "wheelset modes", [](const simulation::ScalingPoint& p) { return double(p.wheelset_modes); }},
      {"rail cut-off", "rtf_vs_rail_cutoff", "rail cut-off frequency [Hz]", [](const simulation::ScalingPoint& p) { return p.value; }},
      {"sleepers", "rtf_vs_sleepers", "sleepers", [](const simulation::ScalingPoint& p) { return double(p.sleepers); }}};
  for (const Sweep& sw : sweeps) {
    harness::Figure fig;
    fig.name = sw.name;
    fig.title = std::string("Fast path: real-time factor against ") + sw.x_label;
    fig.x_label = sw.x_label;
    fig.y_label = "real-time factor [-]";
    harness::Series series{"fast path", {}, {}, harness::Series::Style::linespoints};
    for (const auto& p : pts) {
      if (p.parameter != sw.parameter) continue;
      series.x.push_back(sw.x(p));
      series.y.push_back(p.real_time_factor);
    }
    fig.series.push_back(std::move(series));
    out.add_figure(std::move(fig));
  }
  const auto rail_modes = [](const simulation::ScalingPoint& p) { return double(p.rail_modes); };
  const auto wheelset_modes = [](const simulation::ScalingPoint& p) { return double(p.wheelset_modes); };
  out.measure("step_cost_exponent_in_rail_modes_cutoff", cost_exponent(pts, "rail cut-off", rail_modes));
  out.measure("step_cost_exponent_in_rail_modes_sleepers", cost_exponent(pts, "sleepers", rail_modes));
  out.measure("step_cost_exponent_in_wheelset_modes", cost_exponent(pts, "wheelset modes", wheelset_modes));
  return out;
}

}  // namespace

harness::CaseTable simulation_fast_path_cases() {
  return {
      {"verification/simulation/fast-path-agreement",
       "Fast integration path against the reference path on the wheel-flat impact (peaks, RMS difference)",
       false, fast_path_agreement,
       {"validation/cases/tangent-wheel-flat.toml", "validation/cases/curve-wheel-flat.toml"}},
      {"verification/simulation/fast-path-scaling",
       "Fast path's real-time factor against wheelset modes, rail cut-off and sleepers (table and figures)",
       false, fast_path_scaling,
       {"validation/cases/tangent-wheel-flat.toml"}},
  };
}

}  // namespace railvv::verification
