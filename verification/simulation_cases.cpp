// Verification of the coupled simulation (docs/modelling.md#steady-state-first): the steady state's
// equilibrium against the closed-form load balance, and the integrator's convergence in the time
// step on the wheel-flat impact.
#include "bench/case.hpp"

#include <algorithm>
#include <cmath>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::verification {

namespace {

double peak(const simulation::Signals& s, const std::string& channel) {
  const auto& v = s[channel];
  return *std::max_element(v.begin(), v.end());
}

harness::Outcome steady_state_balance(const harness::CaseContext& ctx) {
  // The paper's curve (150 km/h, R 1000 m, cant 150 mm) with the rigid wheelset on a short
  // track: in the steady state the contact forces carry the seat forces and the weight and
  // inertial loads of the canted frame. Closed form (Newton's second law along Z_T and Y_T):
  //   sum of vertical forces = seats + m (g cos(phi) + V^2/R sin(phi)),
  //   sum of lateral forces  = lateral seat force + m (V^2/R cos(phi) - g sin(phi)).
  const std::string deck = R"(
[run]
speed_kmh = 150.0
[curve]
radius_m = 1000.0
cant_m = 0.150
[wheelset]
model = "rigid"
[track]
sleepers = 20
max_frequency_Hz = 2000.0
[boundary]
outer_vertical_N = 55000.0
inner_vertical_N = 50000.0
lateral_N = 500.0
)";
  const simulation::Scenario s = deck::read_scenario(ctx.parse_deck(deck, "verification/simulation/steady-state-balance"));
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  const double m = model.wheelset().section().integrals(s.wheelset.material.density_kg_per_m3).mass_kg;
  const double phi = s.cant_angle_rad(), a = s.run.speed_m_s * s.run.speed_m_s / *s.curve.radius_m, g = 9.81;
  const auto& o = ss.evaluation.wheels[0].forces;
  const auto& i = ss.evaluation.wheels[1].forces;
  harness::Outcome out;
  out.measure("vertical_sum_N", o.vertical_N + i.vertical_N,
              *s.boundary.outer_vertical_N + *s.boundary.inner_vertical_N + m * (g * std::cos(phi) + a * std::sin(phi)));
  out.measure("lateral_sum_N", o.lateral_N + i.lateral_N, s.boundary.lateral_N + m * (a * std::cos(phi) - g * std::sin(phi)));
  out.report("outer_vertical_N", o.vertical_N, "N");
  out.report("inner_vertical_N", i.vertical_N, "N");
  out.report("outer_lateral_N", o.lateral_N, "N");
  out.report("inner_lateral_N", i.lateral_N, "N");
  out.report("outer_longitudinal_N", o.longitudinal_N, "N");
  out.report("yaw_rad", ss.evaluation.wheels[0].yaw_rad, "rad");
  out.report("newton_iterations", ss.newton_iterations, "-");
  out.note(ss.summary());
  return out;
}

harness::Outcome time_step_convergence(const harness::CaseContext& ctx) {
  // The tangent-track wheel flat (validation/cases/tangent-wheel-flat.toml) at h, h/2 and h/4
  // (h: the step a run of the deck takes, at most an eighth of the stability limit): the impact peak must change by less
  // than 0.5 % from h to h/2; the observed order is log2 of the ratio of successive changes.
  simulation::Scenario s = deck::read_scenario(ctx.load_deck("validation/cases/tangent-wheel-flat.toml"));
  // The reference integrator's convergence: the deck runs the fast path, which
  // verification/simulation/fast-path-agreement holds to this reference at a quarter of its step.
  s.run.integrator = simulation::Integrator::reference;
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  // The reference's default step on this deck (the default, divided into the output step).
  const double h = simulation::run_time_step_s(model);
  std::array<double, 3> peaks{};
  harness::Figure fig;
  fig.name = "flat_impact_time_step";
  fig.title = "Wheel-flat impact on tangent track for three time steps";
  fig.x_label = "t [s]";
  fig.y_label = "outer vertical contact force [kN]";
  for (int k = 0; k < 3; ++k) {
    simulation::SimulationOptions o;
    o.time_step_s = h / std::pow(2.0, k);
    const simulation::SimulationResult r = simulation::simulate(model, ss.state, o);
    peaks[k] = peak(r.signals, "outer_vertical_N");
    harness::Series series{"h = " + std::to_string(*o.time_step_s * 1e6) + " us", {}, {}, harness::Series::Style::lines};
    for (std::size_t i = 0; i < r.signals.samples(); ++i) {
      if (r.signals.time_s()[i] > 0.030 && r.signals.time_s()[i] < 0.045) {
        series.x.push_back(r.signals.time_s()[i]);
        series.y.push_back(1e-3 * r.signals["outer_vertical_N"][i]);
      }
    }
    fig.series.push_back(std::move(series));
    ctx.progress((k + 1) / 3.0);
  }
  harness::Outcome out;
  out.measure("peak_change_h_to_half_rel", std::abs(peaks[1] - peaks[0]) / peaks[1]);
  out.report("peak_h_N", peaks[0], "N");
  out.report("peak_half_h_N", peaks[1], "N");
  out.report("peak_quarter_h_N", peaks[2], "N");
  out.report("observed_order", std::log2(std::abs(peaks[1] - peaks[0]) / std::abs(peaks[2] - peaks[1])), "-");
  out.report("h_s", h, "s");
  out.add_figure(std::move(fig));
  return out;
}

}  // namespace

harness::CaseTable simulation_cases() {
  return {
      {"verification/simulation/steady-state-balance",
       "Steady state in the curve: contact forces balance seat forces, weight and frame inertia (closed form)",
       true, steady_state_balance},
      {"verification/simulation/time-step",
       "Time-step convergence of the wheel-flat impact peak (h, h/2, h/4) and the integrator's observed order",
       false, time_step_convergence,
       {"validation/cases/tangent-wheel-flat.toml"}},
  };
}

}  // namespace railvv::verification
