// `railvv perf --only 'simulation/*'`: the real-time factor of the coupled simulation (target: at
// least 0.2 for the flexible wheelset on the full track; docs/performance.md#the-parts), on the paper's
// curve deck.
#include "harness/perf.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::harness {

namespace {

// `rigid`: the rigid wheelset, which has no real-time target.
PerfResult real_time_factor(const PerfContext& ctx, bool rigid) {
  simulation::Scenario s = deck::read_scenario(deck::Deck::load(ctx.source_dir / "validation/cases/paper-curve.toml"));
  s.wheelset.rigid = rigid;
  s.run.integrator = simulation::Integrator::reference;  // the fast path has its own, fast-path/*
  s.run.duration_s = 0.01;
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState steady = simulation::solve_steady_state(model);
  const simulation::SimulationResult r = simulation::simulate(model, steady.state);
  PerfResult out;
  const double rtf = r.real_time_factor();
  out.figures.push_back({"real-time factor", rtf, "x", rigid ? "" : ">= 0.2", rigid ? std::optional<bool>() : std::optional<bool>(rtf >= 0.2)});
  out.figures.push_back({"time per step", 1e6 * r.wall_s / r.steps, "us", "", std::nullopt});
  out.figures.push_back({"time step", 1e6 * r.time_step_s, "us", "", std::nullopt});
  out.notes.push_back(std::to_string(model.wheelset_modes()) + " wheelset modes, " +
                      std::to_string(model.track().rail(track::Side::outer).mode_count()) + " + " +
                      std::to_string(model.track().rail(track::Side::inner).mode_count()) + " rail modes, " +
                      std::to_string(model.track().sleepers()) + " sleepers; " + std::to_string(r.steps) + " steps");
  return out;
}

}  // namespace

void add_simulation_perf(PerfRegistry& registry) {
  registry.add({"simulation/flexible", "Coupled simulation, paper's curve case, flexible wheelset: real-time factor (one core)",
                [](const PerfContext& ctx) { return real_time_factor(ctx, false); }});
  registry.add({"simulation/rigid", "Coupled simulation, paper's curve case, rigid wheelset: real-time factor (one core)",
                [](const PerfContext& ctx) { return real_time_factor(ctx, true); }});
}

}  // namespace railvv::harness
