// Verification of the coupled simulation against two conservation/linear-theory closed forms
// (docs/modelling.md#incremental-penetration): the total mechanical energy of an undamped,
// frictionless free vibration of the standing wheelset on the track
// (verification/simulation/energy), and the dynamic contact force of a tiny harmonic rail
// irregularity against the receptance coupling of wheelset, Hertz spring and track
// (verification/simulation/linear-limit).
#include "bench/case.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>

#include "bench/number_format.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "verification/simulation_energy.hpp"
#include "verification/simulation_receptance.hpp"

namespace railvv::verification {

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Energy


struct EnergyRun {
  double h_s = 0.0;
  double drift_rel = 0.0;       // max |E(t) - E(0)| / (E(0) - E_steady)
  double final_rel = 0.0;       // (E(T) - E(0)) / (E(0) - E_steady)
  double table_corrected_rel = 0.0;  // the same for E(t) less eq. (38)'s geometry terms
  std::vector<double> t_s, error_rel, corrected_rel;
  std::vector<EnergyBudget> budgets;  // every `sample_every` steps, perturbation part (minus steady)
  double wall_s = 0.0;
};

// `point_motion_in_increments`: whether the model's eq. (38) increments hold the contact points'
// travel over the deformed wheel and rail (penetration = "paper"), which the corrected budget then
// removes with ContactPointMotion; with "material_points" they hold none, and only the table's
// terms are removed.
EnergyRun free_vibration(const simulation::CoupledModel& model, const simulation::CoupledState& start, const EnergyBudget& steady, double h, double T,
                         const std::function<void(double)>& progress) {
  const bool point_motion_in_increments = model.scenario().contact.penetration == contact::PenetrationIncrement::paper;
  const auto t0 = std::chrono::steady_clock::now();
  simulation::CentralDifference integ(model, h, start);
  const EnergyBudget e0 = energy_budget(model, integ.state(), integ.evaluation());
  const double vibration = e0.total_J() - steady.total_J();
  EnergyRun run;
  run.h_s = h;
  const long steps = std::lround(T / h);
  const long every = std::max(1L, steps / 2000);
  double table_source = 0.0;
  const ContactPointMotion motion(model);
  simulation::Evaluation previous = integ.evaluation();
  simulation::CoupledState previous_state = integ.state();
  for (long k = 0; k <= steps; ++k) {
    if (k > 0) {
      integ.step();
      table_source += table_geometry_energy_J(previous, integ.evaluation(), !point_motion_in_increments);
      if (point_motion_in_increments) table_source += motion.energy_J(previous_state, previous, integ.state(), integ.evaluation());
      previous = integ.evaluation();
      previous_state = integ.state();
    }
    const EnergyBudget e = energy_budget(model, integ.state(), integ.evaluation());
    const double err = (e.total_J() - e0.total_J()) / vibration;
    const double corrected = err - table_source / vibration;
    run.drift_rel = std::max(run.drift_rel, std::abs(err));
    run.table_corrected_rel = std::max(run.table_corrected_rel, std::abs(corrected));
    if (k % every == 0 || k == steps) {
      run.t_s.push_back(integ.state().t_s);
      run.error_rel.push_back(err);
      run.corrected_rel.push_back(corrected);
      run.budgets.push_back(e - steady);
    }
    if (k == steps) run.final_rel = err;
    if (k % 1000 == 0) progress(static_cast<double>(k) / steps);
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

harness::Outcome energy_conservation(const harness::CaseContext& ctx) {
  // The flexible wheelset standing on the paper's track (Table 1, 70 sleepers, rail modes to
  // 8 kHz), tangent, with nothing that dissipates: released from the steady state lifted by 5 um,
  // it vibrates freely. The total energy (verification/simulation_energy.hpp) must stay that of
  // the start to rel. 1e-4 of the vibration's energy E(0) - E_steady over 0.1 s. The explicit
  // integrator (velocity Verlet here: no velocity-dependent force) conserves a modified energy;
  // the physical one oscillates by about (omega h)^2 / 4 of the energy in a mode of frequency
  // omega, so the step is chosen small against the frequencies the release excites: a quarter
  // of the accuracy-set default step, and the run is repeated at twice that step to show the
  // error is the integrator's (second order: four times larger), not the coupling's (which would
  // not fall with h).
  //
  // Finding: the budget as defined drifts by ~7 % of the vibration's energy, independently of h.
  // Eq. (38)'s incremental penetration takes n . (r(t) - r(t - dt)) at the contact points of each
  // step, so when a point moves over the statically deformed wheel or rail it changes p by
  // n . dr/ds ds, on which the normal force does no work (and the table's delta and C change with
  // the lateral position). energy_drift_less_eq38_geometry_rel removes exactly those terms
  // (verification/simulation_energy.hpp) and is what the coupling and integrator conserve.
  // With penetration = "material_points" the travel term is gone from the dynamics, and the table's
  // slope force (contact::table_slope_force_N) does the work of the table's delta and C changing
  // with the lateral position: the plain budget is conserved, nothing removed (without that force
  // it moved by ~14 %).
  const simulation::Scenario s = undamped_standing_scenario(ctx, false, 70, std::nullopt);
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  const EnergyBudget steady = energy_budget(model, ss.state, ss.evaluation);

  constexpr double lift_m = 5e-6, duration_s = 0.1;
  simulation::CoupledState start = ss.state;
  start.q += lift_m * model.wheelset().tensors().translation.col(2);  // a rigid lift along +Z_T

  const double h_default = simulation::default_time_step_s(model);
  const double h = h_default / 4.0;
  const EnergyRun fine = free_vibration(model, start, steady, h, duration_s, [&](double f) { ctx.progress(0.4 * f); });
  const EnergyRun coarse =
      free_vibration(model, start, steady, 2.0 * h, duration_s, [&](double f) { ctx.progress(0.4 + 0.2 * f); });

  // The same release with [contact] penetration = "material_points" (contact::PenetrationIncrement):
  // eq. (38)'s increments taken on the material at each step's contact points, so that the points'
  // travel over the deformed wheel and rail adds nothing to the penetration, and the table's slope
  // force balancing its delta and C changes. Its budget is checked as it stands.
  simulation::Scenario s_material = s;
  s_material.contact.penetration = contact::PenetrationIncrement::material_points;
  const simulation::CoupledModel material = simulation::CoupledModel::build(s_material, ctx.cache_dir);
  const simulation::SteadyState ss_material = simulation::solve_steady_state(material);
  const EnergyBudget steady_material = energy_budget(material, ss_material.state, ss_material.evaluation);
  simulation::CoupledState start_material = ss_material.state;
  start_material.q += lift_m * material.wheelset().tensors().translation.col(2);
  const EnergyRun fine_m = free_vibration(material, start_material, steady_material, h, duration_s,
                                          [&](double f) { ctx.progress(0.6 + 0.27 * f); });
  const EnergyRun coarse_m = free_vibration(material, start_material, steady_material, 2.0 * h, duration_s,
                                            [&](double f) { ctx.progress(0.87 + 0.13 * f); });

  harness::Outcome out;
  out.measure("energy_drift_rel", fine.drift_rel);
  out.report("energy_drift_double_step_rel", coarse.drift_rel, "1");
  out.report("drift_ratio_double_step", coarse.drift_rel / fine.drift_rel, "1");
  out.report("energy_final_rel", fine.final_rel, "1");
  // What eq. (38)'s increments add without a force doing work on it (verification/simulation_energy.hpp:
  // the contact points' travel over the deformed wheel and rail, the table's delta and C changes):
  // the energy less those terms is what the coupling and the integrator must conserve.
  out.measure("energy_drift_less_eq38_geometry_rel", fine.table_corrected_rel);
  out.report("energy_drift_less_eq38_geometry_double_step_rel", coarse.table_corrected_rel, "1");
  out.report("eq38_geometry_drift_ratio_double_step", coarse.table_corrected_rel / fine.table_corrected_rel, "1");
  out.measure("energy_drift_material_points_rel", fine_m.drift_rel);
  out.report("energy_drift_material_points_double_step_rel", coarse_m.drift_rel, "1");
  out.report("material_points_drift_ratio_double_step", coarse_m.drift_rel / fine_m.drift_rel, "1");
  // Points entering or leaving the table's list while in contact (table_geometry_energy_J), the one
  // term left that no force balances: zero unless the release moves the wheels across such a row.
  out.report("material_points_list_change_energy_rel", fine_m.drift_rel - fine_m.table_corrected_rel, "1");
  out.report("steady_total_difference_material_points_J", steady_material.total_J() - steady.total_J(), "J");
  out.report("time_step_s", h, "s");
  out.report("default_time_step_s", h_default, "s");
  out.report("vibration_energy_J", fine.budgets.front().total_J(), "J");
  const EnergyBudget& b0 = fine.budgets.front();
  out.report("start_hertz_J", b0.hertz_J, "J");
  out.report("start_load_J", b0.load_J, "J");
  out.report("start_suspension_J", b0.suspension_J, "J");
  out.report("steady_total_J", steady.total_J(), "J");
  out.report("steady_magnitude_J", steady.magnitude_J(), "J");
  out.report_timing("wall_fine_s", fine.wall_s, "s");
  out.note("steady state: " + ss.summary());
  out.note("steady energy budget (absolute): " + steady.summary());
  out.note("perturbation energy at t = 0 (minus steady): " + b0.summary());
  out.note("perturbation energy at t = 0.1 s (minus steady): " + fine.budgets.back().summary());

  // Energy components over time (minus the steady state's) and the total's error.
  harness::Figure comp;
  comp.name = "energy_components";
  comp.title = "Free vibration (V = 0, undamped, frictionless): energy components above the steady state";
  comp.x_label = "t [s]";
  comp.y_label = "energy [J]";
  auto series = [&](const std::string& label, double EnergyBudget::*field) {
    harness::Series se{label, fine.t_s, {}, harness::Series::Style::lines};
    for (const auto& b : fine.budgets) se.y.push_back(b.*field);
    comp.series.push_back(std::move(se));
  };
  series("wheelset kinetic", &EnergyBudget::wheelset_kinetic_J);
  series("wheelset strain", &EnergyBudget::wheelset_strain_J);
  series("rails kinetic", &EnergyBudget::rail_kinetic_J);
  series("rails strain", &EnergyBudget::rail_strain_J);
  series("sleepers kinetic", &EnergyBudget::sleeper_kinetic_J);
  series("supports", &EnergyBudget::support_J);
  series("suspension", &EnergyBudget::suspension_J);
  series("Hertz", &EnergyBudget::hertz_J);
  series("constant loads", &EnergyBudget::load_J);
  out.add_figure(std::move(comp));

  harness::Figure err;
  err.name = "energy_error";
  err.title = "Total energy error relative to the vibration's energy";
  err.x_label = "t [s]";
  err.y_label = "(E(t) - E(0)) / (E(0) - E_steady)";
  err.series.push_back({"h = " + harness::format_fixed(h * 1e6, 3) + " us", fine.t_s, fine.error_rel, harness::Series::Style::lines});
  err.series.push_back({"h = " + harness::format_fixed(2 * h * 1e6, 3) + " us", coarse.t_s, coarse.error_rel, harness::Series::Style::lines});
  err.series.push_back({"less eq. (38)'s geometry terms, h = " + harness::format_fixed(h * 1e6, 3) + " us", fine.t_s, fine.corrected_rel,
                        harness::Series::Style::lines});
  err.series.push_back({"penetration = material_points, h = " + harness::format_fixed(h * 1e6, 3) + " us", fine_m.t_s, fine_m.error_rel,
                        harness::Series::Style::lines});
  err.bands.push_back({"+-1e-4", {0.0, duration_s}, {-1e-4, -1e-4}, {1e-4, 1e-4}});
  out.add_figure(std::move(err));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Linear limit

// Least-squares fit of x(t) = c0 + c1 t + a cos(w t) + b sin(w t) over [t_from, t_to]: the complex
// amplitude a - i b of the e^{i w t} convention.
std::complex<double> harmonic_amplitude(const std::vector<double>& t, const std::vector<double>& x, double w,
                                        double t_from, double t_to) {
  std::vector<int> idx;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t_from && t[i] <= t_to) idx.push_back(static_cast<int>(i));
  }
  Eigen::MatrixXd A(idx.size(), 4);
  Eigen::VectorXd y(idx.size());
  const double tm = 0.5 * (t_from + t_to);
  for (std::size_t r = 0; r < idx.size(); ++r) {
    const double ti = t[idx[r]];
    A.row(r) << 1.0, ti - tm, std::cos(w * ti), std::sin(w * ti);
    y(r) = x[idx[r]];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
  return {c(2), -c(3)};
}

harness::Outcome linear_limit(const harness::CaseContext& ctx) {
  // The flexible wheelset at V = 0.1 m/s on the paper's tangent track, frictionless contact, a
  // harmonic irregularity of 1e-7 m on both rails in phase (wavelength V/f; the contact's steady
  // approach is about 70 um, so the Hertz law's curvature changes the force by ~1e-3 of its
  // dynamic part), starting at mid-span from the steady state with z(0) = 0. The wheel moves 1.5 cm
  // over the run: the track's receptance at the window's mean position stands for it.
  //
  // Choices that make the closed form exact in the linear limit (stated in the check table):
  // friction 0 (creep forces would add tangential coupling that F = z / sum(alpha) has not; at
  // low speed they are a stiff damper dv / V); receptances along the contact normal (the normal
  // is tilted by gamma); both contacts excited in phase, so each receptance is the point plus the
  // cross (other wheel, other rail) receptance by symmetry; the track without residual
  // flexibility (the time-domain track is modally truncated).
  const std::string text = R"(
[run]
speed_m_s = 0.1
start_position_m = 0.3
[track]
residual_flexibility = false
[boundary]
# The free wheelset under its weight's share: the closed form knows no bogie (and friction 0
# leaves a vehicle no creep to steer by).
source = "explicit"
)";
  simulation::Scenario base = deck::read_scenario(ctx.parse_deck(text, "verification/simulation/linear-limit"));
  base.contact.friction = 0.0;
  constexpr double amplitude_m = 1e-7, duration_s = 0.15;
  const std::array<double, 5> frequencies{100.0, 250.0, 400.0, 600.0, 800.0};

  harness::Outcome out;
  harness::Table table;
  table.name = "linear_limit";
  table.title = "Dynamic vertical contact force per unit irregularity: coupled run against the receptance coupling";
  table.columns = {"f [Hz]", "|alpha_wheel,11| [m/N]", "alpha_contact,11 [m/N]", "|alpha_rail,11| [m/N]", "closed form |F/z| [N/m]",
                   "run |F/z| [N/m]", "ratio", "phase diff [deg]", "window A/B change"};
  harness::Figure fig;
  fig.name = "linear_limit";
  fig.title = "Dynamic vertical contact force per unit rail irregularity (outer wheel)";
  fig.x_label = "f [Hz]";
  fig.y_label = "|F/z| [N/m]";
  fig.axes = harness::Figure::Axes::log_y;
  harness::Series closed{"receptance coupling", {}, {}, harness::Series::Style::lines};
  harness::Series measured{"coupled run", {}, {}, harness::Series::Style::points};
  for (std::size_t k = 0; k < frequencies.size(); ++k) {
    const double f = frequencies[k], w = 2.0 * kPi * f;
    simulation::Scenario s = base;
    s.excitation.kind = excitation::ExcitationKind::corrugation;
    s.excitation.wavelength_m = s.run.speed_m_s / f;
    s.excitation.amplitude_m = amplitude_m;
    // z(x) = A cos(k x + phase) = A sin(w t) along x = x0 + V t.
    const double phase = -0.5 * kPi - 2.0 * kPi / s.excitation.wavelength_m * s.run.start_position_m;
    s.excitation.outer_phase_rad = s.excitation.inner_phase_rad = phase;
    const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
    const simulation::SteadyState ss = simulation::solve_steady_state(model);
    simulation::CentralDifference integ(model, simulation::default_time_step_s(model), ss.state);
    std::vector<double> t, Fo, Fi;
    while (integ.state().t_s < duration_s) {
      integ.step();
      t.push_back(integ.state().t_s);
      Fo.push_back(integ.evaluation().wheels[0].forces.vertical_N);
      Fi.push_back(integ.evaluation().wheels[1].forces.vertical_N);
    }
    // Windows of whole cycles after the start transient: [T/3, T] for the check, and its halves
    // to show what the transient leaves.
    const double cycles_from = std::ceil(duration_s / 3.0 * f) / f;
    const double whole = std::floor((duration_s - cycles_from) * f) / f;
    const double half = std::floor(0.5 * whole * f) / f;
    const std::complex<double> z(0.0, -amplitude_m);  // A sin(w t) = Re(-i A e^{i w t})
    const std::complex<double> F = harmonic_amplitude(t, Fo, w, cycles_from, cycles_from + whole) / z;
    const std::complex<double> Fa = harmonic_amplitude(t, Fo, w, cycles_from, cycles_from + half) / z;
    const std::complex<double> Fb = harmonic_amplitude(t, Fo, w, cycles_from + whole - half, cycles_from + whole) / z;
    const std::complex<double> F_inner = harmonic_amplitude(t, Fi, w, cycles_from, cycles_from + whole) / z;

    const LinearContactCoupling coupling(model, ss.evaluation, 0.5 * (cycles_from + cycles_from + whole));
    const ContactReceptances r = coupling.at(f);
    const std::complex<double> F_cf = r.vertical_force_per_m();
    const std::string tag = std::to_string(static_cast<int>(f)) + "Hz";
    out.measure("force_per_irregularity_" + tag + "_N_per_m", std::abs(F), std::abs(F_cf));
    out.report("phase_difference_" + tag + "_deg", std::arg(F / F_cf) * 180.0 / kPi, "deg");
    out.report("inner_to_outer_" + tag, std::abs(F_inner / F), "1");
    out.report("window_halves_change_" + tag, std::abs(Fa - Fb) / std::abs(F), "1");
    table.rows.push_back({harness::format_fixed(f, 0), harness::format_scientific(std::abs(r.wheel_m_per_N(0, 0)), 4), harness::format_scientific(r.contact_m_per_N(0, 0).real(), 4),
                          harness::format_scientific(std::abs(r.rail_m_per_N(0, 0)), 4), harness::format_scientific(std::abs(F_cf), 4), harness::format_scientific(std::abs(F), 4),
                          harness::format_fixed(std::abs(F) / std::abs(F_cf), 4), harness::format_fixed(std::arg(F / F_cf) * 180.0 / kPi, 2),
                          harness::format_fixed(std::abs(Fa - Fb) / std::abs(F), 4)});
    closed.x.push_back(f);
    closed.y.push_back(std::abs(F_cf));
    measured.x.push_back(f);
    measured.y.push_back(std::abs(F));
    out.note(r.summary());
    if (k == 0) {
      out.report("contact_points", coupling.points(), "1");
      for (int a = 0; a < coupling.points(); ++a) {
        out.report("hertz_stiffness_point_" + std::to_string(a + 1) + "_N_per_m", coupling.hertz_stiffness_N_per_m()(a), "N/m");
        out.report("contact_angle_point_" + std::to_string(a + 1) + "_rad", std::acos(coupling.cos_gamma()(a)), "rad");
      }
      out.report("time_step_s", integ.time_step_s(), "s");
      out.note("steady state: " + ss.summary());
    }
    ctx.progress((k + 1.0) / frequencies.size());
  }
  fig.series.push_back(std::move(closed));
  fig.series.push_back(std::move(measured));
  out.add_figure(std::move(fig));
  out.add_table(std::move(table));
  return out;
}

}  // namespace

harness::CaseTable simulation_energy_cases() {
  return {
      {"verification/simulation/energy",
       "Undamped frictionless free vibration of the standing wheelset on the track conserves the total energy",
       false, energy_conservation},
      {"verification/simulation/linear-limit",
       "Tiny harmonic rail irregularity at low speed: contact force against the receptance coupling of wheelset, Hertz spring and track",
       false, linear_limit},
  };
}

}  // namespace railvv::verification
