#include "model/simulation/simulation.hpp"


#include <array>
#include <chrono>
#include <cmath>
#include <sstream>

namespace railvv::simulation {

std::string SimulationOptions::summary() const {
  std::string s = time_step_s ? "time step " + std::to_string(*time_step_s) + " s" : "time step: the integrator's default";
  if (integrator) s += ", " + std::string(to_string(*integrator)) + " integrator";
  if (output_step_s) s += ", output every " + std::to_string(*output_step_s) + " s";
  return s;
}

double SimulationResult::real_time_factor() const {
  const double simulated = steps * time_step_s;
  return wall_s > 0.0 ? simulated / wall_s : 0.0;
}

std::string SimulationResult::summary() const {
  std::ostringstream s;
  s << steps << " steps of " << time_step_s << " s in " << wall_s << " s wall after " << setup_s << " s of set-up (real-time factor "
    << real_time_factor() << "), " << signals.samples() << " output samples";
  return s.str();
}

double default_time_step_s(const CoupledModel& model) { return model.stable_time_step_s() / 8.0; }

double fast_time_step_s(const CoupledModel& model) { return 3.0 * default_time_step_s(model); }

namespace {

// The run's output channels, resolved before the first step: recording a sample builds no name,
// looks none up and, with the samples reserved, allocates nothing.
class Recorder {
 public:
  Recorder(const CoupledModel& model, Signals& signals, std::size_t samples) : model_(model), signals_(signals) {
    signals_.reserve(samples);
    for (Side w : geometry::kSides) {
      const std::string p(geometry::name(w));
      WheelChannels& c = wheels_[geometry::index(w)];
      c.vertical = signals_.channel(p + "_vertical_N");
      c.lateral = signals_.channel(p + "_lateral_N");
      c.longitudinal = signals_.channel(p + "_longitudinal_N");
      for (int i = 0; i < contact::kMaxContactPoints; ++i) c.normal[i] = signals_.channel(p + "_normal_" + std::to_string(i + 1) + "_N");
      c.creepage_x = signals_.channel(p + "_creepage_x_1");
      c.creepage_y = signals_.channel(p + "_creepage_y_1");
      c.spin = signals_.channel(p + "_spin_creepage_1_per_m");
      c.contact_lateral = signals_.channel(p + "_contact_lateral_m");
      c.penetration = signals_.channel(p + "_penetration_m");
      c.wheel_vertical = signals_.channel(p + "_wheel_vertical_m");
      c.rail_vertical = signals_.channel(p + "_rail_vertical_m");
    }
    wheelset_lateral_ = signals_.channel("wheelset_lateral_m");
    wheelset_yaw_ = signals_.channel("wheelset_yaw_rad");
  }

  // One sample of every channel at the integrator's current state.
  void operator()(const CoupledState& state, const Evaluation& e) {
    signals_.append_time(state.t_s);
    for (Side w : geometry::kSides) {
      const WheelRail& r = e.wheels[geometry::index(w)];
      const WheelChannels& c = wheels_[geometry::index(w)];
      signals_.append(c.vertical, r.forces.vertical_N);
      signals_.append(c.lateral, r.forces.lateral_N);
      signals_.append(c.longitudinal, r.forces.longitudinal_N);
      for (int i = 0; i < contact::kMaxContactPoints; ++i) signals_.append(c.normal[i], r.forces.points[i].normal_N);
      const contact::Creepage& xi = r.forces.points[r.primary].creepage;
      signals_.append(c.creepage_x, xi.longitudinal);
      signals_.append(c.creepage_y, xi.lateral);
      signals_.append(c.spin, xi.spin_per_m);
      signals_.append(c.contact_lateral, r.lateral_relative_m);
      signals_.append(c.penetration, r.penetration_m[r.primary]);
      signals_.append(c.wheel_vertical, r.wheel_vertical_m);
      signals_.append(c.rail_vertical, r.rail_vertical_m);
    }
    signals_.append(wheelset_lateral_, 0.5 * (model_.lateral_displacement_m(Side::outer, state.q) +
                                              model_.lateral_displacement_m(Side::inner, state.q)));
    signals_.append(wheelset_yaw_, model_.yaw_rad(state.q));
  }

 private:
  struct WheelChannels {
    Signals::Channel vertical, lateral, longitudinal;
    std::array<Signals::Channel, contact::kMaxContactPoints> normal;
    Signals::Channel creepage_x, creepage_y, spin, contact_lateral, penetration, wheel_vertical, rail_vertical;
  };
  const CoupledModel& model_;
  Signals& signals_;
  std::array<WheelChannels, 2> wheels_;
  Signals::Channel wheelset_lateral_, wheelset_yaw_;
};

// `options`: the integrator's own, after the model, the step and the state.
template <CoupledIntegrator Integrator, class... IntegratorOptions>
SimulationResult run_with(const CoupledModel& model, double h, double output_step_s, CoupledState initial,
                          const std::function<void(double)>& progress, const IntegratorOptions&... options) {
  const RunOptions& run = model.scenario().run;
  const auto t_setup = std::chrono::steady_clock::now();
  Integrator integ(model, h, std::move(initial), options...);
  const auto t0 = std::chrono::steady_clock::now();
  SimulationResult result;
  result.setup_s = std::chrono::duration<double>(t0 - t_setup).count();
  result.time_step_s = h;
  const long steps = std::lround(run.duration_s / h);
  const long every = std::max(1L, std::lround(output_step_s / h));
  Recorder record(model, result.signals, static_cast<std::size_t>(steps / every + 1));
  record(integ.state(), integ.evaluation());
  for (long k = 1; k <= steps; ++k) {
    integ.step();
    if (k % every == 0) record(integ.state_for_outputs(), integ.evaluation());
    if (k % 2000 == 0) progress(static_cast<double>(k) / steps);
  }
  result.steps = integ.steps();
  result.timing = integ.timing();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace

double run_time_step_s(const CoupledModel& model, const SimulationOptions& options) {
  const RunOptions& run = model.scenario().run;
  const Integrator integrator = options.integrator.value_or(run.integrator);
  const double output = options.output_step_s.value_or(run.output_step_s);
  const std::optional<double> given = options.time_step_s ? options.time_step_s : run.time_step_s;
  // A default step is shortened to divide the output step, so that the signals are sampled at
  // exactly the rate asked for; a given step is kept and the output lands on its multiples.
  const double limit = integrator == Integrator::fast ? fast_time_step_s(model) : default_time_step_s(model);
  return given ? *given : output / std::ceil(output / limit);
}

SimulationResult simulate(const CoupledModel& model, CoupledState initial, const SimulationOptions& options,
                          const std::function<void(double)>& progress) {
  const Integrator integrator = options.integrator.value_or(model.scenario().run.integrator);
  const double output = options.output_step_s.value_or(model.scenario().run.output_step_s);
  const double h = run_time_step_s(model, options);
  return integrator == Integrator::fast
             ? run_with<FastIntegrator>(model, h, output, std::move(initial), progress, FastIntegratorOptions{.phase_timing = options.phase_timing})
             : run_with<CentralDifference>(model, h, output, std::move(initial), progress);
}

}  // namespace railvv::simulation
