#include "model/simulation/scaling.hpp"

#include <sstream>
#include <utility>

#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::simulation {

std::string ScalingPoint::summary() const {
  std::ostringstream s;
  s << parameter << " " << value << ": " << wheelset_modes << " wheelset modes, " << rail_modes << " rail modes, " << sleepers
    << " sleepers; " << us_per_step << " us per step of " << 1e6 * time_step_s << " us (" << timing.summary(steps)
    << "), real-time factor " << real_time_factor;
  return s.str();
}

namespace {

constexpr int kRuns = 3;

ScalingPoint measure(const std::string& parameter, double value, const Scenario& s, const std::filesystem::path& cache_dir) {
  const CoupledModel model = CoupledModel::build(s, cache_dir);
  const SteadyState steady = solve_steady_state(model);
  SimulationOptions o;
  o.integrator = Integrator::fast;
  o.time_step_s = fast_time_step_s(model);
  o.phase_timing = true;
  // Best of three runs: on a shared machine a run's wall time is its own cost plus whatever
  // preempted it, and a short run's split can take a whole preemption into one part.
  SimulationResult r = simulate(model, steady.state, o);
  for (int k = 1; k < kRuns; ++k) {
    SimulationResult again = simulate(model, steady.state, o);
    if (again.wall_s < r.wall_s) r = std::move(again);
  }
  ScalingPoint p;
  p.parameter = parameter;
  p.value = value;
  p.wheelset_modes = model.wheelset_modes();
  p.rail_modes = model.track().rail(track::Side::outer).mode_count() + model.track().rail(track::Side::inner).mode_count();
  p.sleepers = model.track().sleepers();
  p.time_step_s = r.time_step_s;
  p.steps = r.steps;
  p.us_per_step = 1e6 * r.wall_s / r.steps;
  p.real_time_factor = r.real_time_factor();
  p.timing = *r.timing;
  return p;
}

}  // namespace

std::vector<ScalingPoint> fast_path_scaling(const Scenario& base, const std::filesystem::path& cache_dir, double duration_s) {
  Scenario b = base;
  b.run.duration_s = duration_s;
  b.run.integrator = Integrator::fast;
  std::vector<ScalingPoint> out;
  for (double f : {0.0, 2000.0, 3000.0, 4300.0}) {
    Scenario s = b;
    s.wheelset.rigid = f == 0.0;
    if (f > 0.0) s.wheelset.max_frequency_Hz = f;
    out.push_back(measure("wheelset modes", f, s, cache_dir));
  }
  for (double f : {2000.0, 4000.0, 8000.0}) {
    Scenario s = b;
    s.track.max_frequency_Hz = f;
    out.push_back(measure("rail cut-off", f, s, cache_dir));
  }
  for (int n : {20, 35, 70}) {
    Scenario s = b;
    s.track.sleepers = n;
    out.push_back(measure("sleepers", n, s, cache_dir));
  }
  return out;
}

}  // namespace railvv::simulation
