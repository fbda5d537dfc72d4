// Validation of the coupled wheelset-track simulation against the paper's Section 5:
// the boundary calibration against Table 2 and the wheel-flat impact on tangent track (Fig. 13).
// Their decks live in validation/cases/. Long runs: none is quick.
#include "bench/case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "calibration/boundary_targets.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "validation/bands.hpp"

namespace railvv::validation {

using geometry::Side;

namespace {

// What the cases read of one wheel-flat run of a deck (from its steady state): the contact forces'
// histories, the summaries and the real-time factor. The bench keeps every run it computed for the
// other cases (bench/run_memo.hpp), so the rest of the run's signals is not kept.
struct FlatRun {
  simulation::Signals forces;  // t_s and <wheel>_<component>_N, for outer and inner
  std::string steady_summary;
  std::string run_summary;
  double real_time_factor = 0.0;

  const std::vector<double>& channel(const std::string& wheel, const char* component) const {
    return forces[wheel + "_" + component + "_N"];
  }
  // Largest magnitude of the force's excursion in its steady direction (the longitudinal and
  // lateral forces of the curve are negative on one wheel).
  double peak(const std::string& wheel, const char* component) const {
    const auto& v = channel(wheel, component);
    const double steady = v.front();
    double best = 0.0;
    for (double x : v) best = std::max(best, steady >= 0.0 ? x : -x);
    return best;
  }
  double steady_vertical(const std::string& wheel) const { return channel(wheel, "vertical").front(); }
  bool lost_contact_before_peak(const std::string& wheel) const {
    const auto& f = channel(wheel, "vertical");
    const auto at_peak = std::max_element(f.begin(), f.end());
    return *std::min_element(f.begin(), at_peak) == 0.0;
  }
};

simulation::Scenario scenario_of(const deck::Deck& d, bool rigid) {
  simulation::Scenario s = deck::read_scenario(d);
  s.wheelset.rigid = rigid;
  return s;
}

simulation::Scenario deck_scenario(const harness::CaseContext& ctx, const char* deck, bool rigid) {
  return scenario_of(ctx.load_deck(std::string("validation/cases/") + deck), rigid);
}

// The wheel-flat run of a deck, with the flexible or the rigid wheelset whatever the deck says.
template <bool rigid>
FlatRun flat_run(const deck::Deck& d, const std::filesystem::path& cache_dir) {
  const simulation::CoupledModel model = simulation::CoupledModel::build(scenario_of(d, rigid), cache_dir);
  const simulation::SteadyState steady = simulation::solve_steady_state(model);
  const simulation::SimulationResult result = simulation::simulate(model, steady.state);
  FlatRun r;
  r.forces.reserve(result.signals.samples());
  for (std::size_t i = 0; i < result.signals.samples(); ++i) {
    r.forces.append_time(result.signals.time_s()[i]);
    for (const char* wheel : {"outer", "inner"}) {
      for (const char* component : {"vertical", "lateral", "longitudinal"}) {
        const std::string channel = std::string(wheel) + "_" + component + "_N";
        r.forces.append(channel, result.signals[channel][i]);
      }
    }
  }
  r.steady_summary = steady.summary();
  r.run_summary = result.summary();
  r.real_time_factor = result.real_time_factor();
  return r;
}

// The run of `deck` (validation/cases/) as `ctx` reads it, computed once in the bench: the curve's
// flat is shared by wheel-flat-curve, curve-against-tangent and rigid-against-flexible, the band
// points of their common inputs by their bands.
std::shared_ptr<const FlatRun> run_flat(const harness::CaseContext& ctx, const char* deck, bool rigid) {
  const deck::Deck d = ctx.load_deck(std::string("validation/cases/") + deck);
  return ctx.runs->get(rigid ? flat_run<true> : flat_run<false>, d, ctx.cache_dir);
}

// The flat's impact comes half a turn after the start (flat_angle_rad = pi: 35.7 ms at 150 km/h),
// its peak within a millisecond after it whatever the depth, position, friction or wheelset; the
// band study's runs stop at 50 ms instead of the decks' 70 ms, before the next turn's impact.
const deck::Overrides kFlatBandRun = {{"run.duration_s", 0.05, "band study: the first impact"}};

// Hypercube points: 64 for the flats' own peaks; 32 for the ratios, whose points are two runs each,
// so that the whole bench stays within its 10 minutes on two cores (docs/sweeps-and-bands.md#bands-under-uncertainty).
constexpr int kFlatLhsPoints = 64, kRatioLhsPoints = 32;

uncertainty::Quantities tangent_claims(const FlatRun& r) { return {{"peak_vertical_N", r.peak("outer", "vertical")}}; }

uncertainty::Quantities curve_claims(const FlatRun& r) {
  return {{"outer_peak_vertical_N", r.peak("outer", "vertical")},
          {"outer_peak_over_steady", r.peak("outer", "vertical") / r.steady_vertical("outer")},
          {"inner_peak_over_steady", r.peak("inner", "vertical") / r.steady_vertical("inner")}};
}

uncertainty::Quantities curve_tangent_claims(const FlatRun& curve, const FlatRun& tangent) {
  return {{"peak_vertical_curve_over_tangent", curve.peak("outer", "vertical") / tangent.peak("outer", "vertical")}};
}

uncertainty::Quantities rigid_flexible_claims(const FlatRun& rigid, const FlatRun& flexible) {
  uncertainty::Quantities q;
  for (const char* component : {"vertical", "longitudinal", "lateral"}) {
    q[std::string("outer_peak_") + component + "_rigid_over_flexible"] = rigid.peak("outer", component) / flexible.peak("outer", component);
  }
  return q;
}

harness::Figure flat_figure(const std::vector<std::pair<std::string, const FlatRun*>>& runs, const char* component,
                            const std::string& name, const std::string& title) {
  harness::Figure f;
  f.name = name;
  f.title = title;
  f.x_label = "t [s]";
  f.y_label = std::string(component) + " contact force on the rail [kN]";
  for (const auto& [label, run] : runs) {
    for (const char* wheel : {"outer", "inner"}) {
      harness::Series series{label + std::string(", ") + wheel + " wheel", {}, {}, harness::Series::Style::lines};
      const auto& v = run->channel(wheel, component);
      for (std::size_t i = 0; i < v.size(); ++i) {
        series.x.push_back(run->forces.time_s()[i]);
        series.y.push_back(1e-3 * v[i]);
      }
      f.series.push_back(std::move(series));
    }
  }
  return f;
}

harness::Outcome wheel_flat_tangent(const harness::CaseContext& ctx) {
  const auto r = run_flat(ctx, "tangent-wheel-flat.toml", false);
  harness::Outcome out;
  for (const auto& [q, v] : tangent_claims(*r)) out.measure(q, v);
  out.measure("contact_lost_before_impact", r->lost_contact_before_peak("outer") ? 1.0 : 0.0);
  out.report("steady_vertical_N", r->steady_vertical("outer"), "N");
  out.report("peak_over_steady", r->peak("outer", "vertical") / r->steady_vertical("outer"), "-");
  out.report_timing("real_time_factor", r->real_time_factor, "-");
  out.add_figure(flat_figure({{"flexible", r.get()}}, "vertical", "vertical_force",
                             "Vertical contact forces, 50 mm wheel flat, tangent track, 150 km/h (cf. Fig. 13)"));
  out.note(r->steady_summary);
  out.note(r->run_summary);
  validation::add_bands(out, ctx, {"validation/coupled/wheel-flat-tangent", {"peak_vertical_N"}, kFlatLhsPoints, kFlatBandRun},
                        [](const harness::CaseContext& c) { return tangent_claims(*run_flat(c, "tangent-wheel-flat.toml", false)); });
  return out;
}

harness::Outcome wheel_flat_curve(const harness::CaseContext& ctx) {
  const auto r = run_flat(ctx, "curve-wheel-flat.toml", false);
  harness::Outcome out;
  for (const auto& [q, v] : curve_claims(*r)) out.measure(q, v);
  out.measure("lateral_peak_larger_on_outer", r->peak("outer", "lateral") > r->peak("inner", "lateral") ? 1.0 : 0.0);
  out.measure("contact_lost_both_wheels",
              r->lost_contact_before_peak("outer") && r->lost_contact_before_peak("inner") ? 1.0 : 0.0);
  for (const char* wheel : {"outer", "inner"}) {
    const std::string w(wheel);
    out.report(w + "_steady_vertical_N", r->steady_vertical(w), "N");
    out.report(w + "_peak_vertical_N", r->peak(w, "vertical"), "N");
    out.report(w + "_peak_lateral_N", r->peak(w, "lateral"), "N");
    out.report(w + "_peak_longitudinal_N", r->peak(w, "longitudinal"), "N");
  }
  const std::vector<std::pair<std::string, const FlatRun*>> runs{{"flexible", r.get()}};
  out.add_figure(flat_figure(runs, "vertical", "vertical_force", "Vertical contact forces, 50 mm wheel flat, R 1000 m, 150 km/h (cf. Fig. 10)"));
  out.add_figure(flat_figure(runs, "lateral", "lateral_force", "Lateral contact forces, 50 mm wheel flat, R 1000 m, 150 km/h (cf. Fig. 11)"));
  out.add_figure(flat_figure(runs, "longitudinal", "longitudinal_force",
                             "Longitudinal contact forces, 50 mm wheel flat, R 1000 m, 150 km/h (cf. Fig. 12)"));
  out.note(r->steady_summary);
  out.note(r->run_summary);
  validation::add_bands(out, ctx,
                        {"validation/coupled/wheel-flat-curve", {"outer_peak_vertical_N", "outer_peak_over_steady", "inner_peak_over_steady"},
                         kFlatLhsPoints, kFlatBandRun},
                        [](const harness::CaseContext& c) { return curve_claims(*run_flat(c, "curve-wheel-flat.toml", false)); });
  return out;
}

harness::Outcome curve_against_tangent(const harness::CaseContext& ctx) {
  const auto curve = run_flat(ctx, "curve-wheel-flat.toml", false);
  const auto tangent = run_flat(ctx, "tangent-wheel-flat.toml", false);
  harness::Outcome out;
  for (const auto& [q, v] : curve_tangent_claims(*curve, *tangent)) out.measure(q, v);
  out.report("curve_outer_peak_vertical_N", curve->peak("outer", "vertical"), "N");
  out.report("tangent_peak_vertical_N", tangent->peak("outer", "vertical"), "N");
  harness::Figure f = flat_figure({{"curve", curve.get()}}, "vertical", "curve_and_tangent",
                                  "Vertical contact forces, 50 mm wheel flat, curve and tangent track (cf. Figs. 10 and 13)");
  harness::Series t{"tangent track", tangent->forces.time_s(), {}, harness::Series::Style::lines};
  for (double v : tangent->channel("outer", "vertical")) t.y.push_back(1e-3 * v);
  f.series.push_back(std::move(t));
  out.add_figure(std::move(f));
  validation::add_bands(out, ctx, {"validation/coupled/curve-against-tangent", {"peak_vertical_curve_over_tangent"}, kRatioLhsPoints, kFlatBandRun},
                        [](const harness::CaseContext& c) {
                          return curve_tangent_claims(*run_flat(c, "curve-wheel-flat.toml", false),
                                                      *run_flat(c, "tangent-wheel-flat.toml", false));
                        });
  return out;
}

harness::Outcome rigid_against_flexible(const harness::CaseContext& ctx) {
  const auto flexible = run_flat(ctx, "curve-wheel-flat.toml", false);
  const auto rigid = run_flat(ctx, "curve-wheel-flat.toml", true);
  harness::Outcome out;
  for (const auto& [q, v] : rigid_flexible_claims(*rigid, *flexible)) out.measure(q, v);
  for (const char* component : {"vertical", "longitudinal", "lateral"}) {
    out.report(std::string("outer_peak_") + component + "_rigid_N", rigid->peak("outer", component), "N");
    out.report(std::string("outer_peak_") + component + "_flexible_N", flexible->peak("outer", component), "N");
  }
  const std::vector<std::pair<std::string, const FlatRun*>> runs{{"flexible", flexible.get()}, {"rigid", rigid.get()}};
  for (const char* component : {"vertical", "lateral", "longitudinal"}) {
    out.add_figure(flat_figure(runs, component, std::string(component) + "_force",
                               std::string(component) + " contact forces, rigid and flexible wheelset, curve wheel flat (cf. Figs. 10-12)"));
  }
  validation::add_bands(out, ctx,
                        {"validation/coupled/rigid-against-flexible",
                         {"outer_peak_longitudinal_rigid_over_flexible", "outer_peak_lateral_rigid_over_flexible"}, kRatioLhsPoints, kFlatBandRun},
                        [](const harness::CaseContext& c) {
                          return rigid_flexible_claims(*run_flat(c, "curve-wheel-flat.toml", true), *run_flat(c, "curve-wheel-flat.toml", false));
                        });
  return out;
}

// The wheelset's equilibrium: contact forces against seat forces, weight and the canted frame's
// inertial loads, relative to the axle load.
struct Balance {
  double vertical_rel, lateral_rel;
};
Balance balance(const simulation::Scenario& s, const simulation::CoupledModel& model, const simulation::BoundaryConditions& b,
                const simulation::Evaluation& e) {
  const double m = model.wheelset().section().integrals(s.wheelset.material.density_kg_per_m3).mass_kg;
  const double phi = s.cant_angle_rad(), a = s.run.speed_m_s * s.run.speed_m_s / *s.curve.radius_m, g = 9.81;
  const auto& o = e.wheels[0].forces;
  const auto& i = e.wheels[1].forces;
  return {(o.vertical_N + i.vertical_N - *b.outer_vertical_N - *b.inner_vertical_N - m * (g * std::cos(phi) + a * std::sin(phi))) /
              s.wheelset.axle_load_N,
          (o.lateral_N + i.lateral_N - b.lateral_N - m * (a * std::cos(phi) - g * std::sin(phi))) / s.wheelset.axle_load_N};
}

// The paper's angle of attack: Table 2's signs put its Y_T towards the curve centre (see
// references/validation/coupled/calibration.csv), so its yaw is minus ours.
double angle_of_attack_rad(const simulation::Evaluation& e) { return -e.wheels[0].yaw_rad; }

// The decks of the paper's curve, which share the calibrated [boundary].
constexpr const char* kCurveDecks[] = {"paper-curve.toml", "curve-wheel-flat.toml", "curve-corrugation.toml",
                                       "curve-random-roughness.toml"};

// The boundary fitted to Table 2 on the paper's curve as `d` reads it (paper-curve.toml), to the
// targets of the repository the deck was read under.
calibration::BoundaryCalibration fitted_boundary(const deck::Deck& d, const std::filesystem::path& cache_dir) {
  return calibration::calibrate_boundary(
      simulation::CoupledModel::build(scenario_of(d, false), cache_dir),
      calibration_cases::boundary_targets_from(d.root().data_root() / "references/validation/coupled/calibration.csv"));
}

// The calibration of paper-curve.toml as `ctx` reads it, once in the bench.
std::shared_ptr<const calibration::BoundaryCalibration> calibration_of(const harness::CaseContext& ctx) {
  return ctx.runs->get(fitted_boundary, ctx.load_deck("validation/cases/paper-curve.toml"), ctx.cache_dir);
}

harness::Outcome boundary_calibration(const harness::CaseContext& ctx) {
  const simulation::Scenario s = deck_scenario(ctx, "paper-curve.toml", false);
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const auto fit = calibration_of(ctx);
  const calibration::BoundaryCalibration& c = *fit;
  const auto& o = c.steady.evaluation.wheels[0].forces;
  const auto& i = c.steady.evaluation.wheels[1].forces;
  harness::Outcome out;
  out.measure("outer_vertical_N", o.vertical_N);
  out.measure("inner_vertical_N", i.vertical_N);
  out.measure("lateral_sum_N", o.lateral_N + i.lateral_N);
  out.measure("outer_longitudinal_N", o.longitudinal_N);
  out.measure("inner_longitudinal_N", i.longitudinal_N);
  const Balance bal = balance(s, model, c.boundary, c.steady.evaluation);
  out.measure("boundary_balance_vertical_rel", bal.vertical_rel);
  out.measure("boundary_balance_lateral_rel", bal.lateral_rel);
  out.measure("angle_of_attack_rad", angle_of_attack_rad(c.steady.evaluation));
  // Every curve deck's [boundary] must be this calibration's (rounded as written there).
  double force_difference = 0.0, offset_difference = 0.0;
  for (const char* deck : kCurveDecks) {
    const simulation::BoundaryConditions& d = deck_scenario(ctx, deck, false).boundary;
    force_difference = std::max({force_difference, std::abs(*d.outer_vertical_N - *c.boundary.outer_vertical_N),
                                 std::abs(*d.inner_vertical_N - *c.boundary.inner_vertical_N), std::abs(d.lateral_N - c.boundary.lateral_N)});
    offset_difference = std::max({offset_difference, std::abs(d.outer_longitudinal_offset_m - c.boundary.outer_longitudinal_offset_m),
                                  std::abs(d.inner_longitudinal_offset_m - c.boundary.inner_longitudinal_offset_m)});
  }
  out.measure("deck_boundary_force_difference_N", force_difference);
  out.measure("deck_boundary_offset_difference_m", offset_difference);
  out.report("seat_outer_vertical_N", *c.boundary.outer_vertical_N, "N");
  out.report("seat_inner_vertical_N", *c.boundary.inner_vertical_N, "N");
  out.report("seat_lateral_N", c.boundary.lateral_N, "N");
  out.report("bogie_offset_outer_m", c.boundary.outer_longitudinal_offset_m, "m");
  out.report("bogie_offset_inner_m", c.boundary.inner_longitudinal_offset_m, "m");
  out.report("outer_lateral_N", o.lateral_N, "N");
  out.report("inner_lateral_N", i.lateral_N, "N");
  out.report("ceres_iterations", c.iterations, "-");
  out.report("ceres_converged", c.converged ? 1.0 : 0.0, "-");
  // The steady spin's moment balance F_o R_o = -F_i R_i fixes the pair's asymmetry by the rolling
  // radii at the fitted position: |F_i| - |F_o|, against the 100 N the two tolerances allow.
  out.report("longitudinal_pair_asymmetry_N", std::abs(i.longitudinal_N) - std::abs(o.longitudinal_N), "N");
  out.note(c.summary());
  // Each point whose deck differs from those fitted refits the boundary (a Ceres solve), so the band
  // is one at a time only, over the inputs that move a steady state (input_ranges.csv's applies_to).
  validation::add_bands(out, ctx, {"validation/coupled/calibration", {"outer_longitudinal_N", "inner_longitudinal_N"}, 0, {}},
                        [](const harness::CaseContext& c) {
                          const auto b = calibration_of(c);
                          return uncertainty::Quantities{{"outer_longitudinal_N", b->steady.evaluation.wheels[0].forces.longitudinal_N},
                                                         {"inner_longitudinal_N", b->steady.evaluation.wheels[1].forces.longitudinal_N}};
                        });
  return out;
}

harness::Outcome table2_prediction(const harness::CaseContext& ctx) {
  harness::Outcome out;
  harness::Table table;
  table.name = "table2";
  table.title = "Steady state under the calibrated boundary (forces of the wheel on the rail, docs/conventions.md signs)";
  table.columns = {"quantity", "flexible model [kN]", "rigid model [kN]"};
  std::array<simulation::SteadyState, 2> steady;
  for (int k = 0; k < 2; ++k) {
    const simulation::CoupledModel model =
        simulation::CoupledModel::build(deck_scenario(ctx, "paper-curve.toml", k == 1), ctx.cache_dir);
    steady[k] = simulation::solve_steady_state(model);
  }
  const auto& flex = steady[0].evaluation.wheels;
  const auto& rigid = steady[1].evaluation.wheels;
  for (Side w : geometry::kSides) {
    const int j = geometry::index(w);
    const std::string name(geometry::name(w));
    out.measure(name + "_vertical_N", flex[j].forces.vertical_N);
    out.measure(name + "_lateral_N", flex[j].forces.lateral_N);
    out.measure(name + "_longitudinal_N", flex[j].forces.longitudinal_N);
    out.report("rigid_" + name + "_vertical_N", rigid[j].forces.vertical_N, "N");
    out.report("rigid_" + name + "_lateral_N", rigid[j].forces.lateral_N, "N");
    out.report("rigid_" + name + "_longitudinal_N", rigid[j].forces.longitudinal_N, "N");
    auto kN = [](double v) { return std::to_string(1e-3 * v); };
    table.rows.push_back({name + " vertical", kN(flex[j].forces.vertical_N), kN(rigid[j].forces.vertical_N)});
    table.rows.push_back({name + " lateral", kN(flex[j].forces.lateral_N), kN(rigid[j].forces.lateral_N)});
    table.rows.push_back({name + " longitudinal", kN(flex[j].forces.longitudinal_N), kN(rigid[j].forces.longitudinal_N)});
  }
  out.report("angle_of_attack_flexible_rad", angle_of_attack_rad(steady[0].evaluation), "rad");
  out.report("angle_of_attack_rigid_rad", angle_of_attack_rad(steady[1].evaluation), "rad");
  out.add_table(std::move(table));
  out.note("flexible: " + steady[0].summary());
  out.note("rigid: " + steady[1].summary());
  return out;
}

}  // namespace

harness::CaseTable coupled_cases() {
  return {
      {"validation/coupled/calibration",
       "Boundary forces calibrated with Ceres to Table 2's rigid multi-body steady state (flexible wheelset, curve)",
       false, boundary_calibration,
       {"validation/cases/paper-curve.toml", "validation/cases/curve-wheel-flat.toml", "validation/cases/curve-corrugation.toml", "validation/cases/curve-random-roughness.toml"}},
      {"validation/coupled/table2-prediction",
       "Table 2 as prediction: the calibrated flexible steady state against the flexible column (lateral split from the contact model)",
       false, table2_prediction,
       {"validation/cases/paper-curve.toml"}},
      {"validation/coupled/wheel-flat-curve",
       "50 mm wheel flat in the curve at 150 km/h: peak vertical forces, lateral peaks and loss of contact (Figs. 10-12)",
       false, wheel_flat_curve,
       {"validation/cases/curve-wheel-flat.toml"}},
      {"validation/coupled/curve-against-tangent",
       "Wheel flat: peak vertical force in the curve over that on tangent track (Section 5.3, Conclusions)",
       false, curve_against_tangent,
       {"validation/cases/curve-wheel-flat.toml", "validation/cases/tangent-wheel-flat.toml"}},
      {"validation/coupled/rigid-against-flexible",
       "Wheel flat in the curve: rigid over flexible wheelset, outer peak forces (Section 5.3)",
       false, rigid_against_flexible,
       {"validation/cases/curve-wheel-flat.toml"}},
      {"validation/coupled/wheel-flat-tangent",
       "50 mm wheel flat on tangent track at 150 km/h: peak vertical force and loss of contact (Fig. 13)",
       false, wheel_flat_tangent,
       {"validation/cases/tangent-wheel-flat.toml"}},
  };
}

}  // namespace railvv::validation
