// `railvv perf --only 'fast-path/*'`: the fast integration path ([run] integrator = "fast") and
// the reference path side by side on the paper's full model: real-time factor, time per
// step split into contact / wheelset / track, the speed-up, and the agreement of the two (peaks and
// RMS of the six contact forces) on the tangent and the curve wheel flat
// (validation/cases/tangent-wheel-flat.toml, curve-wheel-flat.toml, shortened to the impact).
//
// Real-time factors and times per step are of the stepping (SimulationResult::wall_s); the
// integrator's set-up is reported with the precomputation. The fast path's split is of a second
// run that times its phases, which costs it the clock reads (also a figure).
//
// The reference path's split is by subtraction at the run's final state: the track is
// TrackDynamics::rates, the wheelset the products with eq. (26)'s matrices, the contact the rest of
// CoupledModel::evaluate; the integrator's own update is what the step costs beyond evaluate.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "harness/perf.hpp"
#include "reports/plot.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/agreement.hpp"
#include "model/simulation/fast_rail.hpp"
#include "model/simulation/scaling.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::harness {

namespace {

constexpr double kTangentDuration_s = 0.045, kCurveDuration_s = 0.07;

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

// The floor of a fast step: both rails' modes stepped exactly with their forces held, nothing
// loaded, sampled or folded (FastRail::free_step), from the run's starting state, best of five
// batches. What no choice of contact, support or wheelset solve removes while every rail mode is
// stepped every step; the target (docs/performance.md#the-fast-paths-targets) is a whole step within four times it.
double floor_us_per_step(const simulation::CoupledModel& model, const simulation::CoupledState& start, double h) {
  const track::BlochSupports supports(model.track());
  std::array<simulation::FastRail, 2> rails{
      simulation::FastRail(model.track().rail(track::Side::outer), track::Side::outer, supports, h),
      simulation::FastRail(model.track().rail(track::Side::inner), track::Side::inner, supports, h)};
  constexpr int kSteps = 1000, kBatches = 5;
  double best_s = 0.0;
  for (int b = 0; b < kBatches; ++b) {
    for (int j = 0; j < 2; ++j) rails[j].set_state(start.track.q[j], start.track.qdot[j]);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kSteps; ++i) {
      for (simulation::FastRail& r : rails) r.free_step();
    }
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (b == 0 || t < best_s) best_s = t;
  }
  return 1e6 * best_s / kSteps;
}

// The fast path's step as a multiple of the reference's default: the default (fast_time_step_s)
// and the larger ones whose real-time factor and agreement the trade-off figures show.
constexpr int kDefaultMultiple = 3;
constexpr int kLargerMultiples[] = {4, 5, 6};
constexpr int kCommonMultiple = 60;  // of all of them: every run ends on the same sample

// The worst peak and RMS differences over the six contact forces.
std::pair<double, double> worst_agreement(const simulation::Signals& reference, const simulation::Signals& fast) {
  double peak = 0.0, rms = 0.0;
  for (const char* wheel : {"outer", "inner"}) {
    for (const char* force : {"vertical", "lateral", "longitudinal"}) {
      const simulation::ChannelAgreement a = simulation::agreement(reference, fast, std::string(wheel) + "_" + force + "_N");
      peak = std::max(peak, a.peak_relative);
      rms = std::max(rms, a.rms_relative);
    }
  }
  return {peak, rms};
}

PerfResult side_by_side(const PerfContext& ctx, const std::string& deck_name, bool rigid, double duration_s) {
  simulation::Scenario s = deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases" / deck_name));
  s.wheelset.rigid = rigid;
  // The steps do not depend on the run's duration; the duration is cut to a whole number of every
  // fast step tried, so that all runs end on the same sample.
  const double h_default = simulation::default_time_step_s(simulation::CoupledModel::build(s, ctx.cache_dir));
  s.run.duration_s = kCommonMultiple * h_default * std::floor(duration_s / (kCommonMultiple * h_default));
  // The precomputation from a warm cache: the model (wheelset modes, track, contact table read
  // back), the steady state, and below the fast integrator's set-up.
  const auto t_build = std::chrono::steady_clock::now();
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState steady = simulation::solve_steady_state(model);
  const double model_and_steady_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  // The reference runs at a quarter of its default step, where its contact forces have converged
  // (at the default step its lateral force on tangent track is still ~100 % RMS from the
  // converged run); its cost per step does not depend on the step, so its real-time factor at
  // its default step is that step over the measured wall time per step. It records every
  // default step; each fast run is compared with its samples at the fast run's own output step.
  const double h_ref = 0.25 * h_default, h_fast = simulation::fast_time_step_s(model);
  if (std::abs(h_fast - kDefaultMultiple * h_default) > 1e-12 * h_fast) throw std::logic_error("fast-path perf: the fast step moved");
  auto run = [&](simulation::Integrator integrator, double h, double output_step, bool phase_timing = false) {
    simulation::SimulationOptions o;
    o.time_step_s = h;
    o.integrator = integrator;
    o.output_step_s = output_step;
    o.phase_timing = phase_timing;
    return simulation::simulate(model, steady.state, o);
  };
  const simulation::SimulationResult ref = run(simulation::Integrator::reference, h_ref, h_default);
  // The fast step's cost from a run that reads no clock; its split from a second run that times
  // its phases (FastIntegratorOptions::phase_timing), whose step costs the timers more.
  const simulation::SimulationResult fast = run(simulation::Integrator::fast, h_fast, h_fast);
  const simulation::SimulationResult timed = run(simulation::Integrator::fast, h_fast, h_fast, true);
  const simulation::Signals ref_at_fast = ref.signals.every(kDefaultMultiple);

  PerfResult out;
  // The targets of the fast path (docs/performance.md#the-fast-paths-targets): set for the curve flat, read here on
  // every deck.
  const std::string target_rtf = rigid ? ">= 1.5" : ">= 1.0";
  const double rtf_target = rigid ? 1.5 : 1.0;
  constexpr double kContactTarget_us = 2.5, kFloorMultipleTarget = 4.0;
  const double ref_step_us = 1e6 * ref.wall_s / ref.steps, fast_step_us = 1e6 * fast.wall_s / fast.steps;
  const double ref_rtf = 1e6 * h_default / ref_step_us;
  const ReferenceSplit split = reference_split(model, steady.state, ref_step_us);
  out.figures.push_back({"reference: real-time factor", ref_rtf, "x", "", std::nullopt});
  out.figures.push_back({"reference: time per step", ref_step_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: contact per step", split.contact_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: wheelset per step", split.wheelset_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: track per step", split.track_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: state update per step", split.update_us, "us", "", std::nullopt});
  out.figures.push_back({"reference: time step (default)", 1e6 * h_default, "us", "", std::nullopt});
  out.figures.push_back({"reference: steps at the default step", std::round(s.run.duration_s / h_default), "-", "", std::nullopt});
  const double fast_rtf = fast.real_time_factor();
  out.figures.push_back({"fast: real-time factor", fast_rtf, "x", target_rtf, fast_rtf >= rtf_target});
  out.figures.push_back({"fast: time per step", fast_step_us, "us", "", std::nullopt});
  const double floor_us = floor_us_per_step(model, steady.state, h_fast), over_floor = fast_step_us / floor_us;
  out.figures.push_back({"floor: bare exact step of both rails' modes", floor_us, "us", "", std::nullopt});
  out.figures.push_back({"fast: time per step over the floor", over_floor, "x", "<= 4", over_floor <= kFloorMultipleTarget});
  const double per = 1e6 / timed.steps, contact_us = timed.timing->contact_s * per;
  out.figures.push_back({"fast: contact per step", contact_us, "us", "<= 2.5 us", contact_us <= kContactTarget_us});
  out.figures.push_back({"fast: wheelset per step", timed.timing->wheelset_s * per, "us", "", std::nullopt});
  out.figures.push_back({"fast: track per step", timed.timing->track_s * per, "us", "", std::nullopt});
  out.figures.push_back({"fast: of the track, the rails' passes over their modes", timed.timing->rails_s * per, "us", "", std::nullopt});
  out.figures.push_back({"fast: the phase timers per step (the timed run's step less the untimed one's)",
                         1e6 * timed.wall_s / timed.steps - fast_step_us, "us", "", std::nullopt});
  // What a step may cost for the target (the time step over the target real-time factor), against
  // which the parts above read directly.
  out.figures.push_back({"fast: step budget of the target real-time factor", 1e6 * h_fast / rtf_target, "us", "", std::nullopt});
  out.figures.push_back({"fast: integrator set-up", 1e3 * fast.setup_s, "ms", "", std::nullopt});
  const double cached_s = model_and_steady_s + fast.setup_s;
  out.figures.push_back({"fast: precomputation, cached (model, steady state, set-up)", cached_s, "s", "<= 1 s", cached_s <= 1.0});
  out.figures.push_back({"fast: time step", 1e6 * h_fast, "us", "", std::nullopt});
  out.figures.push_back({"fast: steps", static_cast<double>(fast.steps), "-", "", std::nullopt});
  const double speed_up = fast_rtf / ref_rtf;
  out.figures.push_back({"speed-up", speed_up, "x", ">= 20", speed_up >= 20.0});
  for (const char* wheel : {"outer", "inner"}) {
    for (const char* force : {"vertical", "lateral", "longitudinal"}) {
      const std::string ch = std::string(wheel) + "_" + force + "_N";
      const simulation::ChannelAgreement a = simulation::agreement(ref_at_fast, fast.signals, ch);
      out.figures.push_back({ch + " peak difference", 100.0 * a.peak_relative, "%", "<= 0.5 %", a.peak_relative <= 0.005});
      out.figures.push_back({ch + " RMS difference", 100.0 * a.rms_relative, "%", "<= 1 %", a.rms_relative <= 0.01});
      out.notes.push_back(a.summary());
    }
  }
  // The step's trade-off: larger fast steps, their real-time factor and their agreement.
  for (int m : kLargerMultiples) {
    const double h = m * h_default;
    const simulation::SimulationResult larger = run(simulation::Integrator::fast, h, h);
    const auto [peak, rms] = worst_agreement(ref.signals.every(m), larger.signals);
    std::ostringstream name;
    name << "fast at " << m << "x the reference's default step (" << 1e6 * h << " us): ";
    out.figures.push_back({name.str() + "real-time factor", larger.real_time_factor(), "x", "", std::nullopt});
    out.figures.push_back({name.str() + "worst peak difference", 100.0 * peak, "%", "<= 0.5 %", peak <= 0.005});
    out.figures.push_back({name.str() + "worst RMS difference", 100.0 * rms, "%", "<= 1 %", rms <= 0.01});
  }
  out.notes.push_back(modes_note(model) + "; " + deck_name + ", " + std::to_string(s.run.duration_s) +
                      " s simulated per path; agreement against the reference at a quarter of its default step (" +
                      std::to_string(1e6 * h_ref) + " us); RMS differences against each channel's dynamic RMS");
  return out;
}

// A scaling point's cost per step, whole and by part.
struct StepPart {
  double step_us = 0.0, contact_us = 0.0, wheelset_us = 0.0, track_us = 0.0, rails_us = 0.0;
};

StepPart parts_of(const simulation::ScalingPoint& p) {
  const double per = 1e6 / p.steps;
  return {p.us_per_step, p.timing.contact_s * per, p.timing.wheelset_s * per, p.timing.track_s * per, p.timing.rails_s * per};
}

// The scaling figure: the fast path's cost per step and its split against wheelset modes
// (wheelset max frequency, rigid included), rail modes (the rails' cut-off) and sleepers
// (model/simulation/scaling.hpp), 10 ms per point on the tangent flat. Besides the printed
// figures, it writes fast-path-scaling.csv and two figures (cost against rail modes, against
// wheelset modes) into build/perf/ beside the model cache: PerfContext names no output folder.
PerfResult scaling(const PerfContext& ctx) {
  const simulation::Scenario s = deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases/tangent-wheel-flat.toml"));
  const std::vector<simulation::ScalingPoint> points = simulation::fast_path_scaling(s, ctx.cache_dir, 0.01);
  PerfResult out;
  for (const simulation::ScalingPoint& p : points) {
    std::ostringstream name;
    name << p.parameter << " " << p.value << " (" << p.wheelset_modes << " wheelset, " << p.rail_modes << " rail modes, " << p.sleepers
         << " sleepers)";
    out.figures.push_back({"real-time factor: " + name.str(), p.real_time_factor, "x", "", std::nullopt});
    out.figures.push_back({"time per step: " + name.str(), p.us_per_step, "us", "", std::nullopt});
    out.notes.push_back(p.summary());
  }
  const std::filesystem::path dir = ctx.cache_dir.parent_path() / "perf";
  std::filesystem::create_directories(dir);
  const std::filesystem::path csv = dir / "fast-path-scaling.csv";
  {
    std::ofstream f(csv);
    f << "parameter,value,wheelset_modes,rail_modes,sleepers,time_step_us,step_us,contact_us,wheelset_us,track_us,rails_passes_us,"
         "real_time_factor\n";
    for (const simulation::ScalingPoint& p : points) {
      const StepPart c = parts_of(p);
      f << p.parameter << "," << p.value << "," << p.wheelset_modes << "," << p.rail_modes << "," << p.sleepers << ","
        << 1e6 * p.time_step_s << "," << c.step_us << "," << c.contact_us << "," << c.wheelset_us << "," << c.track_us << ","
        << c.rails_us << "," << p.real_time_factor << "\n";
    }
    if (!f) throw std::runtime_error("fast-path/scaling: cannot write " + csv.string());
  }
  // One figure per swept size: the whole step and each part against the number of modes.
  auto figure = [&](const std::string& parameter, const std::string& name, const std::string& x_label, auto modes_of) {
    harness::Figure fig;
    fig.name = name;
    fig.title = "Fast step's cost against " + x_label + " (tangent wheel flat, one core)";
    fig.x_label = x_label;
    fig.y_label = "us per step";
    const std::pair<const char*, double StepPart::*> parts[] = {{"whole step", &StepPart::step_us},
                                                                 {"contact", &StepPart::contact_us},
                                                                 {"wheelset", &StepPart::wheelset_us},
                                                                 {"track", &StepPart::track_us},
                                                                 {"of the track, the rails' passes", &StepPart::rails_us}};
    for (const auto& [label, member] : parts) {
      harness::Series series{label, {}, {}, harness::Series::Style::linespoints};
      for (const simulation::ScalingPoint& p : points) {
        if (p.parameter != parameter) continue;
        series.x.push_back(modes_of(p));
        series.y.push_back(parts_of(p).*member);
      }
      fig.series.push_back(std::move(series));
    }
    const std::vector<std::filesystem::path> files = reports::plot_figure(fig, dir);
    out.notes.push_back("wrote " + files.front().string());
  };
  figure("rail cut-off", "fast-path-scaling-rail-modes", "rail modes (both rails)", [](const simulation::ScalingPoint& p) { return double(p.rail_modes); });
  figure("wheelset modes", "fast-path-scaling-wheelset-modes", "wheelset modes (the fewest: rigid)",
         [](const simulation::ScalingPoint& p) { return double(p.wheelset_modes); });
  out.notes.push_back("wrote " + csv.string());
  out.notes.push_back("fast path at fast_time_step_s(); wheelset value 0 = rigid; tangent-wheel-flat.toml otherwise");
  return out;
}

}  // namespace

void add_fast_path_perf(PerfRegistry& registry) {
  // The tangent wheel-flat impact is at t ~ 0.036 s, the curve's at ~ 0.05 s: the runs stop after it.
  registry.add({"fast-path/flexible", "Fast vs reference integration, flexible wheelset, full track, tangent wheel flat (one core)",
                [](const PerfContext& ctx) { return side_by_side(ctx, "tangent-wheel-flat.toml", false, kTangentDuration_s); }});
  registry.add({"fast-path/rigid", "Fast vs reference integration, rigid wheelset, full track, tangent wheel flat (one core)",
                [](const PerfContext& ctx) { return side_by_side(ctx, "tangent-wheel-flat.toml", true, kTangentDuration_s); }});
  registry.add({"fast-path/curve-flexible", "Fast vs reference integration, flexible wheelset, full track, curve wheel flat (one core)",
                [](const PerfContext& ctx) { return side_by_side(ctx, "curve-wheel-flat.toml", false, kCurveDuration_s); }});
  registry.add({"fast-path/curve-rigid", "Fast vs reference integration, rigid wheelset, full track, curve wheel flat (one core)",
                [](const PerfContext& ctx) { return side_by_side(ctx, "curve-wheel-flat.toml", true, kCurveDuration_s); }});
  registry.add({"fast-path/scaling", "Fast path: real-time factor against wheelset modes, rail cut-off and sleepers (one core)", scaling});
}

}  // namespace railvv::harness
