#include "bench/case.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "model/contact/contact_table.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "verification/flat_impact_reference.hpp"
#include "verification/track_closed_forms.hpp"

namespace railvv::verification {

namespace {

std::string number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// One coupled run's outer vertical force: the first loss of contact, the return, the peak after it.
struct ImpactRun {
  std::vector<double> t_s, force_N;
  double loss_s = -1.0, recontact_s = -1.0, peak_N = 0.0, peak_s = 0.0, step_s = 0.0;
  std::string summary;
};

ImpactRun run_impact(const simulation::Scenario& s, const harness::CaseContext& ctx) {
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SimulationResult r = simulation::simulate(model, simulation::solve_steady_state(model).state);
  ImpactRun out;
  out.t_s = r.signals.time_s();
  out.force_N = r.signals["outer_vertical_N"];
  out.step_s = r.time_step_s;
  out.summary = r.summary();
  for (std::size_t i = 0; i < out.t_s.size(); ++i) {
    const double F = out.force_N[i], t = out.t_s[i];
    if (out.loss_s < 0.0 && F <= 0.0) out.loss_s = t;
    if (out.loss_s >= 0.0 && out.recontact_s < 0.0 && F > 0.0) out.recontact_s = t;
    if (out.loss_s >= 0.0 && F > out.peak_N) out.peak_N = F, out.peak_s = t;
  }
  return out;
}

// ---- The rigid-track limit ------------------------------------------------------------------
//
// Small model: half the rigid wheelset on the axle box's spring-damper and the contact table's
// Hertz points at the centred wheelset (two on S1002 / UIC60 1:40, 8.5 um apart) over a rail that
// does not move ("no track", not the static track stiffness: the limit is the rigid track).
// Coupled model in the matching limit: the rigid wheelset on the configured track with its supports
// smeared eight times (eight times the sleepers at an eighth of the bay, each an eighth of the
// sleeper's mass: verification/track_closed_forms.hpp smeared_supports), its pads and track bed
// 1e13 N/m (1e4 times Table 1's pad), so the supports do not move, and a rail of UIC60's mass and
// inertia whose Young's modulus is 100 times steel's (references/verification/simulation/
// flat-impact-rigid-rail.csv): between supports 75 mm apart it bends and shears by
// d^3 / (48 EI) + d / (4 kGA) = 8e-13 m/N at most (mid-span), against the Hertz compliance at the
// impact (about 4e-10 m/N). The steel rail's 8e-11 m/N is no rigid limit once the rail's residual
// flexibility carries it exactly: it lowered the peak by 5 %. On the Table 1 bay of 0.6 m with rigid
// supports the span's own compliance (1.3e-9 m/N at mid-span) exceeds the Hertz one and modulates it
// at V / d: the wheel enters the flat at 48-65 kN instead of 60 (measured), so no 0.6 m deck is the
// rigid limit. The flat is the deck's radial deviation (the default flat_form), depth l^2/(16 R0),
// entering 0.2 m after the start.
std::string rigid_track_deck(const std::filesystem::path& rail_file, double flat_angle_rad, double duration_s) {
  return R"([run]
integrator = "fast"
speed_kmh = 150.0
output_step_s = 2e-6
duration_s = )" + number(duration_s) + R"(

[track]
rail = ")" + rail_file.generic_string() + R"("

[wheelset]
model = "rigid"

[excitation]
kind = "wheel_flat"
flat_length_m = 0.050
flat_angle_rad = )" + number(flat_angle_rad) + "\n";
}

constexpr double kRigidTrackFlatAngle_rad = 0.5;

harness::Outcome flat_impact_rigid_track(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const std::string name = "verification/simulation/flat-impact-rigid-track";
  const std::filesystem::path rail = ctx.reference("verification/simulation/flat-impact-rigid-rail.csv");
  const simulation::Scenario base = deck::read_scenario(ctx.parse_deck(rigid_track_deck(rail, kRigidTrackFlatAngle_rad, 0.01), name));
  const wheelset::WheelsetModel ws = wheelset::WheelsetModel::build(base.wheelset, ctx.cache_dir);
  const contact::ContactTable table = contact::ContactTable::build(base.contact);
  contact::WheelContactGeometry g;
  table.interpolate(geometry::Side::outer, 0.0, g);
  const double R0 = base.wheelset.nominal_radius_m;
  const double l = base.excitation.flat_length_m;
  FlatImpactInputs in;
  in.mass_kg = 0.5 * ws.section().integrals(base.wheelset.material.density_kg_per_m3).mass_kg;
  in.static_load_N = 0.5 * base.wheelset.axle_load_N;
  for (const contact::ContactPoint& p : g.points)
    if (p.active) in.points.push_back({p.hertz_C, p.delta_m, p.gamma_rad});
  in.suspension_stiffness_N_per_m = base.suspension.vertical_stiffness_N_per_m;
  in.suspension_damping_Ns_per_m = base.suspension.vertical_damping_Ns_per_m;
  in.speed_m_s = base.run.speed_m_s;
  in.wheel_radius_m = R0;
  in.flat_length_m = l;
  in.flat_depth_m = base.excitation.flat_depth_m.value_or(l * l / (16.0 * R0));
  in.flat_angle_rad = kRigidTrackFlatAngle_rad;
  in.duration_s = (R0 * in.flat_angle_rad + 1.5 * l) / in.speed_m_s;
  const FlatImpactResult ref = simulate_flat_impact(in);
  ctx.progress(0.1);

  simulation::Scenario s = deck::read_scenario(ctx.parse_deck(rigid_track_deck(rail, in.flat_angle_rad, in.duration_s), name));
  s.track = track_cf::smeared_supports(8, s.track);
  s.track.pad_stiffness_N_per_m = s.track.ballast_stiffness_N_per_m = 1e13;
  const ImpactRun model = run_impact(s, ctx);
  ctx.progress(1.0);
  out.measure("loss_of_contact_s", model.loss_s, ref.loss_s);
  out.measure("return_of_contact_s", model.recontact_s, ref.recontact_s);
  out.measure("impact_peak_N", model.peak_N, ref.peak_N);
  out.report("impact_peak_time_s", model.peak_s, "s");
  out.report("reference_impact_peak_time_s", ref.peak_s, "s");
  out.report("flat_angle_rad", in.flat_angle_rad, "rad");
  out.report("pre_flat_force_min_N", *std::min_element(model.force_N.begin(), model.force_N.begin() + model.force_N.size() / 2), "N");
  out.report("pre_flat_force_max_N", *std::max_element(model.force_N.begin(), model.force_N.begin() + model.force_N.size() / 2), "N");
  out.report("model_time_step_s", model.step_s, "s");
  out.report("unsprung_mass_per_wheel_kg", in.mass_kg, "kg");
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    out.report("point_" + std::to_string(i + 1) + "_hertz_C_N_per_m1_5", in.points[i].hertz_C, "N/m^1.5");
    out.report("point_" + std::to_string(i + 1) + "_gap_m", in.points[i].gap_m, "m");
    out.report("point_" + std::to_string(i + 1) + "_gamma_rad", in.points[i].gamma_rad, "rad");
  }

  harness::Figure fig;
  fig.name = "impact_rigid_track";
  fig.title = "Wheel-flat impact, rigid wheelset on a rigid track: coupled model against the small model";
  fig.x_label = "t [ms]";
  fig.y_label = "outer vertical contact force [kN]";
  const double from = ref.loss_s - 0.5e-3, to = ref.peak_s + 1.5e-3;
  harness::Series m{"coupled model (supports 75 mm apart, pads and bed 1e13 N/m, rail E x 100)", {}, {}, harness::Series::Style::lines};
  for (std::size_t i = 0; i < model.t_s.size(); ++i)
    if (model.t_s[i] > from && model.t_s[i] < to) m.x.push_back(1e3 * model.t_s[i]), m.y.push_back(1e-3 * model.force_N[i]);
  harness::Series r{"small model (mass, suspension, Hertz, fixed rail; RK4)", {}, {}, harness::Series::Style::lines};
  for (std::size_t i = 0; i < ref.t_s.size(); ++i)
    if (ref.t_s[i] > from && ref.t_s[i] < to) r.x.push_back(1e3 * ref.t_s[i]), r.y.push_back(1e-3 * ref.force_N[i]);
  fig.series.push_back(std::move(m));
  fig.series.push_back(std::move(r));
  out.add_figure(std::move(fig));
  out.note(model.summary);
  return out;
}

// ---- The impact's position in the bay ---------------------------------------------------------
//
// The paper's tangent flat (validation/cases/tangent-wheel-flat.toml, flexible wheelset, fast path)
// with its impact moved over one bay in 12 steps of d / 12 by either key: flat_angle_rad = pi +
// i d / (12 R0) (the impact later, at x = pi R0 + i d / 12) or run.start_position_m = i d / 12 (the
// same x, at the same time after the start). Both put the flat's first impact at the same place in
// the bay; they differ in the time the run has rolled before it (34.7 ms against 34.7-47.9 ms), so
// their agreement says that the start's transient has gone by the impact, and that the envelope is
// the bay's, not the start's. Runs of 52 ms: the last impact's peak is at 48.8 ms.
constexpr int kBayPositions = 12;

harness::Outcome flat_bay_position(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const simulation::Scenario base = deck::read_scenario(ctx.load_deck("validation/cases/tangent-wheel-flat.toml"));
  const double d = base.track.sleeper_spacing_m, R0 = base.wheelset.nominal_radius_m;
  std::vector<double> x_m, by_angle_N, by_start_N;
  double worst = 0.0;
  for (int i = 0; i < kBayPositions; ++i) {
    const double shift_m = i * d / kBayPositions;
    simulation::Scenario angle = base, start = base;
    angle.run.duration_s = start.run.duration_s = 0.052;
    angle.excitation.flat_angle_rad = base.excitation.flat_angle_rad + shift_m / R0;
    start.run.start_position_m = base.run.start_position_m + shift_m;
    const ImpactRun a = run_impact(angle, ctx), b = run_impact(start, ctx);
    x_m.push_back(std::fmod(R0 * base.excitation.flat_angle_rad + base.run.start_position_m + shift_m, d));
    by_angle_N.push_back(a.peak_N);
    by_start_N.push_back(b.peak_N);
    worst = std::max(worst, std::abs(a.peak_N - b.peak_N) / b.peak_N);
    ctx.progress((i + 1.0) / kBayPositions);
  }
  const auto [lo, hi] = std::minmax_element(by_angle_N.begin(), by_angle_N.end());
  out.measure("angle_and_start_sweeps_max_difference_rel", worst);
  out.report("envelope_min_N", *lo, "N");
  out.report("envelope_max_N", *hi, "N");
  out.report("envelope_swing_N", *hi - *lo, "N");
  out.report("envelope_min_position_m", x_m[lo - by_angle_N.begin()], "m");
  out.report("envelope_max_position_m", x_m[hi - by_angle_N.begin()], "m");
  out.report("nominal_peak_N", by_angle_N.front(), "N");
  harness::Table table{"impact_over_the_bay", "Impact peak of the tangent flat against where its impact falls in the bay (0: over a sleeper)",
                       {"flat centre in the bay [m]", "by flat_angle_rad [kN]", "by run.start_position_m [kN]"}, {}};
  for (int i = 0; i < kBayPositions; ++i) {
    std::ostringstream xs, a, b;
    xs.precision(4), a.precision(5), b.precision(5);
    xs << x_m[i];
    a << 1e-3 * by_angle_N[i];
    b << 1e-3 * by_start_N[i];
    table.rows.push_back({xs.str(), a.str(), b.str()});
  }
  out.add_table(std::move(table));
  harness::Figure fig;
  fig.name = "impact_peak_over_the_bay";
  fig.title = "Tangent wheel flat: impact peak against the flat centre's position in the bay";
  fig.x_label = "flat centre's position in the bay [m] (0: over a sleeper)";
  fig.y_label = "outer vertical impact peak [kN]";
  std::vector<int> order(kBayPositions);
  for (int i = 0; i < kBayPositions; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int p, int q) { return x_m[p] < x_m[q]; });
  harness::Series sa{"by flat_angle_rad", {}, {}, harness::Series::Style::linespoints};
  harness::Series sb{"by run.start_position_m", {}, {}, harness::Series::Style::points};
  for (int i : order) {
    sa.x.push_back(x_m[i]), sa.y.push_back(1e-3 * by_angle_N[i]);
    sb.x.push_back(x_m[i]), sb.y.push_back(1e-3 * by_start_N[i]);
  }
  fig.series.push_back(std::move(sa));
  fig.series.push_back(std::move(sb));
  out.add_figure(std::move(fig));
  return out;
}

}  // namespace

harness::CaseTable simulation_flat_impact_cases() {
  return {
      {"verification/simulation/flat-impact-rigid-track",
       "Wheel flat's loss of contact and impact on a rigid track against an independent mass-Hertz model", false,
       flat_impact_rigid_track},
      {"verification/simulation/flat-bay-position",
       "Wheel-flat impact over the positions of a sleeper bay, by the flat's angle and by the start position (envelope)",
       false, flat_bay_position, {"validation/cases/tangent-wheel-flat.toml"}},
  };
}

}  // namespace railvv::verification
