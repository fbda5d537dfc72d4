#include "bench/case.hpp"

#include <algorithm>
#include <vector>
#include <string>
#include <functional>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <tuple>
#include <limits>
#include <memory>
#include <stdexcept>

#include "bench/number_format.hpp"
#include "model/contact/contact_table.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/simulation/agreement.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/track/track.hpp"
#include "model/wheelset/modal_receptance.hpp"
#include "model/wheelset/wheelset_receptance.hpp"
#include "verification/flat_impact_reference.hpp"
#include "verification/sleeper_passing_force.hpp"
#include "verification/track_closed_forms.hpp"

// The case (references/verification/simulation/sleeper-passing-force.csv argues the tolerances):
//
// Model: the smooth tangent deck (Table 1, 150 km/h, fast path), rigid and flexible wheelset; the
// outer wheel's vertical force over the last ten bays of a 0.25 s run, its harmonics at k V / d read
// against the position x in the bay (x = 0 over a sleeper) and its peak-to-peak.
//
// Estimate (verification/sleeper_passing_force.hpp): per wheel, half the wheelset (its dynamic
// stiffness: the rigid mass, or the flexible wheelset's tread receptance under equal loads on both
// treads) with the axle box's spring-damper, on the Hertz spring linearised at the static load (the
// contact table's C at the centred wheelset), on the rail's point receptance alpha(x, omega) for
// both rails loaded in phase, solved by harmonic balance over the bay (12 harmonics, 64 samples of
// x). The flexible wheel also moves laterally under a vertical load (its tread receptance's cross
// terms), which the contact's creep resists: its estimate adds the lateral degree of freedom,
// Kalker's linear lateral creep (f22 at the static point loads) and the rail's lateral receptance. Two receptances: the infinite Timoshenko rail on periodic point supports (pad, half sleeper,
// ballast; Floquet sum, track_closed_forms.hpp: the exact periodic Green's function, independent of
// model/track/), and the model's own track receptance (CoupledReceptance) with the residual
// flexibility of the modes above the cut-off, as the time integration carries it
// (model/track/rail_residual.hpp): the first tells whether the model's force is the physical one,
// the second whether the time integration reproduces its own track's parametric excitation. The
// estimate on the rail without the residual is reported beside them: what the residual adds.
//
// Why the quasi-stationary receptance: the load moves 41.7 m/s against bending waves on the
// supported rail whose phase speed is above 300 m/s at these frequencies (V / c below 0.15, the
// Doppler shift of the waves' wavenumbers a few per cent), and the rail's static basin spans metres
// against the 0.6 m the wheel travels in a period: the rail's response to a force of frequency
// omega at x is alpha(x, omega) F to that order. The rigid wheelset agrees with it on its own track
// within 3 % (first harmonic and peak-to-peak), which bounds what the formulation leaves out.
namespace railvv::verification {

namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Where the rails' "static" receptance is taken (estimate_basis says why 1 Hz stands for 0).
constexpr double kStaticOmega_rad_s = kTwoPi * 1.0;

// The smooth tangent run: the paper's tangent case (Table 1, 150 km/h, validation/cases/tangent-wheel-flat.toml's
// run keys) without the flat, on the fast path. 0.25 s: the start's transient (the P2-like bounce of
// the wheel on the track, damped within a few tens of ms; the suspension's bounce, damping ratio
// 0.6) has gone by the last ten sleeper periods (0.106-0.25 s), which are analysed.
constexpr const char* kDeck = R"([run]
integrator = "fast"
speed_kmh = 150.0
duration_s = 0.25
output_step_s = 2e-5
)";
constexpr int kPeriods = 10;
constexpr const char* kCaseId = "verification/simulation/sleeper-passing-force";

struct SmoothRun {
  std::vector<double> x_m, force_N;  // the outer wheel's rail position and vertical force, last kPeriods bays
  std::vector<double> wheel_up_m;     // the wheel's vertical displacement at the contact (+Z_T)
  std::vector<double> lateral_N;
  double step_s = 0.0;
  double real_time_factor = 0.0;
  std::string summary;
};

// The smooth run's scenario as case `case_id` reads it (the deck above over the paper's defaults, or the user's).
simulation::Scenario smooth_scenario(const harness::CaseContext& ctx, bool rigid, const std::string& case_id) {
  return deck::read_scenario(
      ctx.parse_deck(std::string(kDeck) + "[wheelset]\nmodel = \"" + (rigid ? "rigid" : "flexible") + "\"\n", case_id));
}

SmoothRun smooth_run(const simulation::Scenario& s, const harness::CaseContext& ctx) {
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SimulationResult r = simulation::simulate(model, simulation::solve_steady_state(model).state);
  const double bay_s = s.track.sleeper_spacing_m / s.run.speed_m_s;
  const auto& t = r.signals.time_s();
  const auto& f = r.signals["outer_vertical_N"];
  const auto& u = r.signals["outer_wheel_vertical_m"];
  const auto& fl = r.signals["outer_lateral_N"];
  SmoothRun out;
  out.step_s = r.time_step_s;
  out.real_time_factor = r.real_time_factor();
  out.summary = r.summary();
  const double from_s = t.back() - kPeriods * bay_s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= from_s + 1e-9) continue;  // a whole number of periods: (from, end]
    out.x_m.push_back(model.rail_position_m(geometry::Side::outer, t[i]));
    out.force_N.push_back(f[i]);
    out.wheel_up_m.push_back(u[i]);
    out.lateral_N.push_back(fl[i]);
  }
  return out;
}

// F_k = mean of F e^{-i 2 pi k x / d} over whole bays (x = 0 over a sleeper): the model's force in
// the estimate's convention.
cd harmonic(const SmoothRun& r, const std::vector<double>& v, double d, int k) {
  cd sum = 0.0;
  for (std::size_t i = 0; i < r.x_m.size(); ++i) sum += v[i] * std::polar(1.0, -kTwoPi * k * r.x_m[i] / d);
  return sum / double(r.x_m.size());
}
cd harmonic(const SmoothRun& r, double d, int k) { return harmonic(r, r.force_N, d, k); }

double peak_to_peak(const SmoothRun& r) {
  const auto [lo, hi] = std::minmax_element(r.force_N.begin(), r.force_N.end());
  return *hi - *lo;
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

// The receptance of both rails loaded in phase at x, on the model's own track (Track, CoupledReceptance),
// with or without the residual flexibility of the modes above the cut-off.
std::function<cd(double, double)> model_track_receptance(const track::TrackOptions& options, const track::RailSection& rail,
                                                         bool residual_flexibility, int samples, double d) {
  track::TrackOptions o = options;
  o.residual_flexibility = residual_flexibility;
  auto track = std::make_shared<const track::Track>(o, track::Curve{}, rail);
  const Eigen::Vector2d head{0.0, rail.head_top_offset_m()};
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  // One solver per sample of the bay (the estimate samples x at d s / samples).
  auto solvers = std::make_shared<std::vector<track::CoupledReceptance>>();
  for (int i = 0; i < samples; ++i) {
    const double x = d * i / samples;
    solvers->emplace_back(*track,
                          std::vector<track::AxisLoad>{track::AxisLoad::force(track::Side::outer, x, head, up),
                                                       track::AxisLoad::force(track::Side::inner, x, head, up)},
                          std::vector<track::AxisProbe>{track::AxisProbe::displacement(track::Side::outer, x, head, up)});
  }
  return [track, solvers, samples, d](double x, double w) {
    const int i = static_cast<int>(std::lround(x / d * samples));
    if (i < 0 || i >= samples || std::abs(x - d * i / samples) > 1e-12) throw std::logic_error("model_track_receptance: x off the samples");
    return (*solvers)[i].solve(w / kTwoPi)[0];
  };
}

// The wheel's dynamic stiffness D_w = 1 / beta + k + i w c: beta the wheelset's vertical receptance at
// the outer tread under equal vertical loads on both treads (point plus cross-wheel; a rigid wheelset:
// -1 / (M w^2), M / 2 per wheel), and the axle box's primary spring-damper (Table 1), which acts at the
// journal and not at the tread: put beside the tread's receptance it errs by its own share of D_w,
// under 1 % at V / d (k + i w c against M w^2 / 2: 0.6 % and 10 % in quadrature).
std::function<cd(double)> wheel_dynamic_stiffness(const wheelset::WheelsetModel& ws, const simulation::Scenario& s, double contact_y_m) {
  const simulation::PrimarySuspension ps = s.suspension;
  const wheelset::TreadPoint outer = wheelset::tread_point(ws, geometry::Side::outer, contact_y_m),
                            inner = wheelset::tread_point(ws, geometry::Side::inner, contact_y_m);
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  const Eigen::RowVectorXd probe = wheelset::tread_projection(ws, outer, up);
  const Eigen::MatrixXd load = (probe + wheelset::tread_projection(ws, inner, up)).transpose();
  const wheelset::ModalDynamics md = wheelset::ModalDynamics::of(
      ws, wheelset::FrameMotion::steady_curve(s.run.speed_m_s, std::numeric_limits<double>::infinity(), 0.0, s.wheelset.nominal_radius_m));
  auto receptance = std::make_shared<const wheelset::ModalReceptance>(md.stiffness, md.damping);
  return [receptance, probe, load, ps](double w) {
    const cd beta = receptance->at(w / kTwoPi, probe, load)(0, 0);
    return 1.0 / beta + cd(ps.vertical_stiffness_N_per_m, w * ps.vertical_damping_Ns_per_m);
  };
}

// The wheel's 2x2 dynamic stiffness on (u_down, u_y) at the outer tread, the inner wheel mirrored
// (equal vertical loads, opposite lateral ones): -(S B S')^-1 with B the tread receptance on (up, +Y)
// under those loads, S = diag(-1, 1) (displacement down), S' = diag(1, -1) (the rail's force on the
// wheel), plus the axle box's vertical and lateral spring-dampers (beside the tread, as above).
std::function<Eigen::Matrix2cd(double)> wheel_dynamic_stiffness_2x2(const wheelset::WheelsetModel& ws, const simulation::Scenario& s,
                                                                    double contact_y_m) {
  const simulation::PrimarySuspension ps = s.suspension;
  const wheelset::TreadPoint outer = wheelset::tread_point(ws, geometry::Side::outer, contact_y_m),
                            inner = wheelset::tread_point(ws, geometry::Side::inner, contact_y_m);
  const Eigen::Vector3d up(0.0, 0.0, 1.0), side(0.0, 1.0, 0.0);
  Eigen::MatrixXd probe(2, ws.mode_count()), load(ws.mode_count(), 2);
  probe.row(0) = wheelset::tread_projection(ws, outer, up);
  probe.row(1) = wheelset::tread_projection(ws, outer, side);
  load.col(0) = (probe.row(0) + wheelset::tread_projection(ws, inner, up)).transpose();
  load.col(1) = (probe.row(1) - wheelset::tread_projection(ws, inner, side)).transpose();
  const wheelset::ModalDynamics md = wheelset::ModalDynamics::of(
      ws, wheelset::FrameMotion::steady_curve(s.run.speed_m_s, std::numeric_limits<double>::infinity(), 0.0, s.wheelset.nominal_radius_m));
  auto receptance = std::make_shared<const wheelset::ModalReceptance>(md.stiffness, md.damping);
  return [receptance, probe, load, ps](double w) {
    const Eigen::Matrix2cd B = receptance->at(w / kTwoPi, probe, load);
    const Eigen::Matrix2cd S = Eigen::Vector2cd(-1.0, 1.0).asDiagonal(), Sp = Eigen::Vector2cd(1.0, -1.0).asDiagonal();
    Eigen::Matrix2cd D = -(S * B * Sp).inverse();
    D(0, 0) += cd(ps.vertical_stiffness_N_per_m, w * ps.vertical_damping_Ns_per_m);
    D(1, 1) += cd(ps.lateral_stiffness_N_per_m, w * ps.lateral_damping_Ns_per_m);
    return D;
  };
}

// The rail's lateral point receptance at the gauge point, both rails pushed outwards (mirrored),
// averaged over the bay's samples (its variation along the bay is left out).
std::function<cd(double)> rail_lateral_receptance(const track::TrackOptions& o, const track::RailSection& rail, int samples, double d) {
  auto track = std::make_shared<const track::Track>(o, track::Curve{}, rail);
  const Eigen::Vector2d gauge{0.0, rail.gauge_point_offset_m()};
  auto solvers = std::make_shared<std::vector<track::CoupledReceptance>>();
  for (int i = 0; i < samples; ++i) {
    const double x = d * i / samples;
    solvers->emplace_back(*track,
                          std::vector<track::AxisLoad>{track::AxisLoad::force(track::Side::outer, x, gauge, {0.0, 1.0, 0.0}),
                                                       track::AxisLoad::force(track::Side::inner, x, gauge, {0.0, -1.0, 0.0})},
                          std::vector<track::AxisProbe>{track::AxisProbe::displacement(track::Side::outer, x, gauge, {0.0, 1.0, 0.0})});
  }
  return [track, solvers](double w) {
    cd sum = 0.0;
    for (const auto& r : *solvers) sum += r.solve(w / kTwoPi)[0];
    return sum / double(solvers->size());
  };
}

// The harmonic balance's inputs common to every estimate of a smooth run's configuration `s`: the bay,
// the speed, half the axle load, the Hertz spring linearised at it (the contact table's C at the
// centred wheelset's primary point), and the exact periodic rail's receptance.
struct EstimateBasis {
  SleeperPassingInputs inputs;  // without the wheel and the rail: 12 harmonics, 64 samples of the bay
  std::function<cd(double, double)> exact_track;
  contact::WheelContactGeometry contact;  // the centred wheelset's outer wheel
  int primary = 0;                        // its primary point
};

EstimateBasis estimate_basis(const simulation::Scenario& s) {
  EstimateBasis b;
  const track::TrackOptions& to = s.track;
  const track::RailSection rail = to.load_rail_section();
  const track_cf::Beam beam = track_cf::vertical_beam(rail);
  const track_cf::Foundation support = track_cf::support_per_rail(to);
  const double d = to.sleeper_spacing_m;
  const double P = 0.5 * s.wheelset.axle_load_N;
  contact::ContactTable::build(s.contact).interpolate(geometry::Side::outer, 0.0, b.contact);
  b.primary = contact::primary_point(b.contact);
  const double C = b.contact.points[b.primary].hertz_C;
  // The rail's modal viscous damping (ratio zeta) as the beam's loss factor 2 zeta (as the
  // pinned-pinned case). The Floquet sum needs omega > 0 (the free rail's static Green's function
  // diverges): the static term is taken at 1 Hz on the ring of the track's own N bays, where the
  // track is quasi-static (its lowest resonance is above 100 Hz: the 1 Hz receptance is the static
  // one within 1e-4) and the ring's sum is direct.
  const double eta = 2.0 * to.rail_modal_damping;
  const double w_static = kStaticOmega_rad_s;
  const int sleepers = to.sleepers;
  b.exact_track = [beam, support, eta, d, w_static, sleepers](double x, double w) {
    return w > 0.0 ? track_cf::periodic_support_receptance(beam, eta, d, support.stiffness(w), w, x, x)
                   : track_cf::periodic_support_receptance_ring(beam, eta, d, support.stiffness(w_static), w_static, x, x, sleepers);
  };
  b.inputs.bay_m = d;
  b.inputs.speed_m_s = s.run.speed_m_s;
  b.inputs.static_load_N = P;
  b.inputs.contact_stiffness_N_per_m = 1.5 * std::pow(C, 2.0 / 3.0) * std::cbrt(P);
  b.inputs.harmonics = 12;
  b.inputs.bay_samples = 64;
  return b;
}

SleeperPassingEstimate estimate(const EstimateBasis& b, const std::function<cd(double)>& wheel,
                                const std::function<cd(double, double)>& track, int harmonics = 12, int samples = 64) {
  SleeperPassingInputs i = b.inputs;
  i.wheel_dynamic_stiffness = wheel;
  i.rail_receptance = track;
  i.harmonics = harmonics;
  i.bay_samples = samples;
  return estimate_sleeper_passing(i);
}

harness::Outcome sleeper_passing_force(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const auto scenario = [&](bool rigid) { return smooth_scenario(ctx, rigid, kCaseId); };
  const simulation::Scenario s = scenario(true);
  const track::TrackOptions& to = s.track;
  const track::RailSection rail = to.load_rail_section();
  const EstimateBasis basis = estimate_basis(s);
  const SleeperPassingInputs& in = basis.inputs;
  const auto& exact_track = basis.exact_track;
  const contact::WheelContactGeometry& g = basis.contact;
  const double d = in.bay_m, V = in.speed_m_s, P = in.static_load_N, k_H = in.contact_stiffness_N_per_m;
  const double w_static = kStaticOmega_rad_s;
  out.report("contact_angle_rad", g.points[basis.primary].gamma_rad, "rad");
  out.report("contact_y_wheel_m", g.points[basis.primary].y_wheel_m, "m");
  const wheelset::WheelsetModel ws_rigid = wheelset::WheelsetModel::build(s.wheelset, ctx.cache_dir);
  const simulation::Scenario s_flexible = scenario(false);
  const wheelset::WheelsetModel ws_flexible = wheelset::WheelsetModel::build(s_flexible.wheelset, ctx.cache_dir);
  const double contact_y_m = g.points[basis.primary].y_wheel_m;
  const auto rigid_wheel = wheel_dynamic_stiffness(ws_rigid, s, contact_y_m), flexible_wheel = wheel_dynamic_stiffness(ws_flexible, s_flexible, contact_y_m);
  const auto estimate = [&basis](const std::function<cd(double)>& wheel, const std::function<cd(double, double)>& track,
                                 int harmonics = 12, int samples = 64) { return verification::estimate(basis, wheel, track, harmonics, samples); };
  const SleeperPassingEstimate rigid_exact = estimate(rigid_wheel, exact_track);
  const SleeperPassingEstimate flexible_exact = estimate(flexible_wheel, exact_track);
  const SleeperPassingEstimate rigid_exact_coarse = estimate(rigid_wheel, exact_track, 6, 32);
  const auto model_track = model_track_receptance(to, rail, to.residual_flexibility, 64, d);
  // The flexible wheel with its lateral motion, Kalker's linear lateral creep at the static point
  // loads (f22 = sum G a_i b_i c22_i, a b scaling with N^(2/3)) and the rail's lateral receptance.
  std::vector<FlatImpactInputs::Point> points;
  for (const contact::ContactPoint& p : g.points)
    if (p.active) points.push_back({p.hertz_C, p.delta_m, p.gamma_rad});
  const StaticContact statics = static_contact(points, P);
  double f22 = 0.0;
  int slot = 0;
  for (const contact::ContactPoint& p : g.points) {
    if (!p.active) continue;
    f22 += s.contact.shear_modulus_Pa() * p.a_ref_m * p.b_ref_m * std::pow(statics.normal_N[slot++] / s.contact.reference_load_N, 2.0 / 3.0) * p.c22;
  }
  SleeperPassingInputs::Lateral lateral{wheel_dynamic_stiffness_2x2(ws_flexible, s_flexible, contact_y_m), f22,
                                        rail_lateral_receptance(to, rail, 16, d)};
  SleeperPassingInputs lateral_inputs = in;
  lateral_inputs.rail_receptance = exact_track;
  lateral_inputs.lateral = lateral;
  const SleeperPassingEstimate flexible_lateral = estimate_sleeper_passing(lateral_inputs);
  lateral_inputs.rail_receptance = model_track;
  const SleeperPassingEstimate flexible_lateral_model = estimate_sleeper_passing(lateral_inputs);
  out.report("estimate_flexible_with_lateral_creep_first_harmonic_N", flexible_lateral.amplitude_N(1), "N");
  out.report("estimate_flexible_with_lateral_creep_peak_to_peak_N", flexible_lateral.peak_to_peak_N(), "N");
  out.report("estimate_flexible_with_lateral_creep_lateral_over_vertical_first_harmonic",
             std::abs(flexible_lateral.lateral_force_N[1] / flexible_lateral.force_N[1]), "-");
  out.report("lateral_creep_coefficient_f22_N", f22, "N");
  const SleeperPassingEstimate rigid_model = estimate(rigid_wheel, model_track);
  const SleeperPassingEstimate rigid_truncated = estimate(rigid_wheel, model_track_receptance(to, rail, false, 64, d));
  ctx.progress(0.2);

  const SmoothRun rigid = smooth_run(s, ctx);
  ctx.progress(0.6);
  const SmoothRun flexible = smooth_run(s_flexible, ctx);
  ctx.progress(1.0);

  const auto check = [&](const std::string& name, const SmoothRun& run, const SleeperPassingEstimate& e) {
    out.measure(name + "_first_harmonic_N", 2.0 * std::abs(harmonic(run, d, 1)), e.amplitude_N(1));
    out.measure(name + "_peak_to_peak_N", peak_to_peak(run), e.peak_to_peak_N());
    out.report(name + "_first_harmonic_phase_minus_estimate_rad", std::arg(harmonic(run, d, 1) / e.force_N[1]), "rad");
  };
  for (const auto& [name, run, wheel] : {std::tuple{"rigid", &rigid, &rigid_wheel}, std::tuple{"flexible", &flexible, &flexible_wheel}}) {
    const cd model_D = harmonic(*run, d, 1) / harmonic(*run, run->wheel_up_m, d, 1), est_D = (*wheel)(kTwoPi * V / d);
    out.report(std::string(name) + "_wheel_dynamic_stiffness_model_re_N_per_m", model_D.real(), "N/m");
    out.report(std::string(name) + "_wheel_dynamic_stiffness_model_im_N_per_m", model_D.imag(), "N/m");
    out.report(std::string(name) + "_wheel_dynamic_stiffness_estimate_re_N_per_m", est_D.real(), "N/m");
    out.report(std::string(name) + "_wheel_dynamic_stiffness_estimate_im_N_per_m", est_D.imag(), "N/m");
    const cd ratio = harmonic(*run, run->lateral_N, d, 1) / harmonic(*run, d, 1);
    out.report(std::string(name) + "_lateral_over_vertical_first_harmonic_re", ratio.real(), "-");
    out.report(std::string(name) + "_lateral_over_vertical_first_harmonic_im", ratio.imag(), "-");
    out.report(std::string(name) + "_steady_lateral_N", run->lateral_N.front(), "N");
    // A diagnostic, not a reference: the estimate with the wheel's dynamic stiffness at V / d taken
    // from the run (the other harmonics' from the receptance) tells whether what the estimate misses
    // is on the wheel's side alone.
    const double w1 = kTwoPi * V / d;
    const SleeperPassingEstimate with_run_wheel = estimate(
        [&wheel_of = *wheel, model_D, w1](double w) { return std::abs(w - w1) < 1e-9 * w1 ? model_D : wheel_of(w); },
        exact_track);
    out.report(std::string(name) + "_estimate_with_the_runs_wheel_at_V_over_d_first_harmonic_N", with_run_wheel.amplitude_N(1), "N");
  }
  check("rigid", rigid, rigid_exact);
  check("flexible", flexible, flexible_lateral);
  check("rigid_on_model_rail", rigid, rigid_model);
  check("flexible_on_model_rail", flexible, flexible_lateral_model);
  out.report("estimate_rigid_first_harmonic_N", rigid_exact.amplitude_N(1), "N");
  out.report("estimate_rigid_peak_to_peak_N", rigid_exact.peak_to_peak_N(), "N");
  out.report("estimate_flexible_vertical_only_first_harmonic_N", flexible_exact.amplitude_N(1), "N");
  out.report("estimate_flexible_vertical_only_peak_to_peak_N", flexible_exact.peak_to_peak_N(), "N");
  out.report("estimate_rigid_without_residual_flexibility_peak_to_peak_N", rigid_truncated.peak_to_peak_N(), "N");
  out.report("estimate_rigid_without_residual_flexibility_first_harmonic_N", rigid_truncated.amplitude_N(1), "N");
  out.report("estimate_first_harmonic_change_6_to_12_harmonics_rel",
             std::abs(rigid_exact_coarse.amplitude_N(1) / rigid_exact.amplitude_N(1) - 1.0), "-");
  out.report("estimate_peak_to_peak_change_6_to_12_harmonics_rel",
             std::abs(rigid_exact_coarse.peak_to_peak_N() / rigid_exact.peak_to_peak_N() - 1.0), "-");
  out.report("linearised_hertz_stiffness_N_per_m", k_H, "N/m");
  out.report("unsprung_mass_per_wheel_kg", 0.5 * ws_rigid.section().integrals(s.wheelset.material.density_kg_per_m3).mass_kg, "kg");
  out.report("static_receptance_over_sleeper_m_per_N", exact_track(0.0, 0.0).real(), "m/N");
  out.report("static_receptance_mid_span_m_per_N", exact_track(0.5 * d, 0.0).real(), "m/N");
  out.report("model_rail_static_receptance_over_sleeper_m_per_N", model_track(0.0, w_static).real(), "m/N");
  out.report("model_rail_static_receptance_mid_span_m_per_N", model_track(0.5 * d, w_static).real(), "m/N");
  out.report("rigid_run_time_step_s", rigid.step_s, "s");

  harness::Table table{"sleeper_passing_harmonics",
                       "Sleeper-passing force harmonics 2|F_k|, outer wheel [N]: the estimates (exact periodic rail; the model's "
                       "rail with and without its residual flexibility) and the model (fast path)",
                       {"harmonic", "f [Hz]", "estimate rigid, exact rail", "estimate rigid, model's rail",
                        "estimate rigid, model's rail without residual", "model rigid",
                        "estimate flexible vertical only, exact rail", "estimate flexible with lateral creep, exact rail", "model flexible"},
                       {}};
  for (int k = 1; k <= 8; ++k)
    table.rows.push_back({std::to_string(k), fixed(k * V / d, 1), fixed(rigid_exact.amplitude_N(k), 1),
                          fixed(rigid_model.amplitude_N(k), 1), fixed(rigid_truncated.amplitude_N(k), 1),
                          fixed(2.0 * std::abs(harmonic(rigid, d, k)), 1),
                          fixed(flexible_exact.amplitude_N(k), 1), fixed(flexible_lateral.amplitude_N(k), 1),
                          fixed(2.0 * std::abs(harmonic(flexible, d, k)), 1)});
  out.add_table(std::move(table));

  harness::Figure fig;
  fig.name = "force_over_the_bay";
  fig.title = "Sleeper-passing vertical force over a bay, smooth tangent track, 150 km/h";
  fig.x_label = "position in the bay x / d (0: over a sleeper)";
  fig.y_label = "outer vertical contact force [kN]";
  for (const auto& [label, run] : {std::pair{"model, rigid wheelset (last 10 bays)", &rigid},
                                   std::pair{"model, flexible wheelset (last 10 bays)", &flexible}}) {
    harness::Series series{label, {}, {}, harness::Series::Style::points};
    for (std::size_t i = 0; i < run->x_m.size(); i += 6) {
      series.x.push_back(std::fmod(run->x_m[i], d) / d);
      series.y.push_back(1e-3 * run->force_N[i]);
    }
    fig.series.push_back(std::move(series));
  }
  for (const auto& [label, e] : {std::pair{"estimate, rigid, exact rail", &rigid_exact},
                                 std::pair{"estimate, rigid, model's rail", &rigid_model},
                                 std::pair{"estimate, rigid, model's rail without residual", &rigid_truncated},
                                 std::pair{"estimate, flexible, vertical only, exact rail", &flexible_exact},
                                 std::pair{"estimate, flexible with lateral creep, exact rail", &flexible_lateral}}) {
    harness::Series series{label, {}, {}, harness::Series::Style::lines};
    for (int i = 0; i <= 200; ++i) {
      series.x.push_back(i / 200.0);
      series.y.push_back(1e-3 * e->force_N_at(d * i / 200.0));
    }
    fig.series.push_back(std::move(series));
  }
  out.add_figure(std::move(fig));
  out.note("rigid: " + rigid.summary);
  out.note("flexible: " + flexible.summary);
  return out;
}


// ---- The rail's cut-off, with and without its residual flexibility --------------------------
//
// The rail keeps its modes to a cut-off (`[track] max_frequency_Hz`) and adds the static
// flexibility of those above it at the contact and the stations (docs/modelling.md#the-rails-residual-flexibility).
// Three views against the cut-off, with the residual and without:
//   - the smooth tangent run's sleeper-passing force, rigid wheelset (the parametric excitation
//     alone): peak-to-peak and first harmonic, beside the exact periodic rail's estimate (as
//     sleeper-passing-force reads it);
//   - the rails' vertical point receptance, both rails in phase, over a sleeper and mid-span,
//     50-1500 Hz: the largest relative difference from the model at 1.5 times the configured cut-off
//     with the residual (the converged reference of verification/track/modal-truncation);
//   - the paper's four runs (validation/cases: tangent and curve wheel flat, curve corrugation and
//     random roughness; flexible wheelset, fast path): every contact force's peak and RMS difference
//     from the run at the configured cut-off with the residual, against the bar the fast path is
//     held to against the reference (0.5 % of the peaks, 1 % RMS): the lowest cut-off within it is
//     the one the step can afford to drop to.
constexpr std::array<double, 5> kCutoffs_Hz{1500.0, 2000.0, 3000.0, 4000.0, 6000.0};  // and the configured one
// The paper's runs at two of them only: each cut-off costs four flexible runs (the bench's time).
constexpr std::array<double, 2> kRunCutoffs_Hz{3000.0, 6000.0};
constexpr std::array<const char*, 4> kPaperDecks{"tangent-wheel-flat.toml", "curve-wheel-flat.toml", "curve-corrugation.toml",
                                                 "curve-random-roughness.toml"};
constexpr double kPeakBar = 0.005, kRmsBar = 0.01;

// The swept cut-offs below the configured one, then the configured one.
template <std::size_t n>
std::vector<double> swept_cutoffs_Hz(const std::array<double, n>& sweep, double configured_Hz) {
  std::vector<double> c;
  for (double f : sweep)
    if (f < configured_Hz) c.push_back(f);
  c.push_back(configured_Hz);
  return c;
}

track::TrackOptions with_cutoff(track::TrackOptions o, double cutoff_Hz, bool residual) {
  o.max_frequency_Hz = cutoff_Hz;
  o.residual_flexibility = residual;
  return o;
}

// The largest |alpha - alpha_ref| / |alpha_ref| of the rails' vertical point receptance over a sleeper
// and mid-span, 60 log-spaced frequencies in [50, 1500] Hz.
double receptance_difference(const track::TrackOptions& o, const track::RailSection& rail,
                             const std::function<cd(double, double)>& reference) {
  const double d = o.sleeper_spacing_m;
  const auto a = model_track_receptance(o, rail, o.residual_flexibility, 2, d);
  const auto& b = reference;
  double worst = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double w = kTwoPi * 50.0 * std::pow(30.0, i / 59.0);
    for (double x : {0.0, 0.5 * d}) worst = std::max(worst, std::abs(a(x, w) - b(x, w)) / std::abs(b(x, w)));
  }
  return worst;
}

// The worst peak and RMS difference over the contact forces of the paper's four runs at a cut-off,
// from the runs at the configured cut-off (`reference`, filled on the first call).
struct DeckAgreement {
  double peak_relative = 0.0, rms_relative = 0.0;
  std::string worst;  // "deck: channel" of the largest peak difference
  double curve_flat_real_time_factor = 0.0;
};

DeckAgreement paper_decks_at(const harness::CaseContext& ctx, double cutoff_Hz, bool residual,
                             std::vector<simulation::Signals>& reference) {
  DeckAgreement a;
  for (std::size_t k = 0; k < kPaperDecks.size(); ++k) {
    simulation::Scenario s = deck::read_scenario(ctx.load_deck(std::string("validation/cases/") + kPaperDecks[k]));
    s.track = with_cutoff(s.track, cutoff_Hz, residual);
    const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
    const simulation::SimulationResult r = simulation::simulate(model, simulation::solve_steady_state(model).state);
    if (std::string(kPaperDecks[k]) == "curve-wheel-flat.toml") a.curve_flat_real_time_factor = r.real_time_factor();
    if (reference.size() <= k) {
      reference.push_back(r.signals);
      continue;
    }
    for (const char* wheel : {"outer", "inner"}) {
      for (const char* force : {"vertical", "lateral", "longitudinal"}) {
        const std::string ch = std::string(wheel) + "_" + force + "_N";
        const simulation::ChannelAgreement c = simulation::agreement(reference[k], r.signals, ch);
        if (c.peak_relative > a.peak_relative) a.peak_relative = c.peak_relative, a.worst = std::string(kPaperDecks[k]) + ": " + ch;
        a.rms_relative = std::max(a.rms_relative, c.rms_relative);
      }
    }
  }
  return a;
}

std::string cutoff_name(double f_Hz) { return fixed(f_Hz, 0) + "Hz"; }

harness::Outcome rail_cutoff_convergence(const harness::CaseContext& ctx) {
  constexpr const char* id = "verification/simulation/rail-cutoff-convergence";
  harness::Outcome out;
  const simulation::Scenario s = smooth_scenario(ctx, true, id);
  const track::RailSection rail = s.track.load_rail_section();
  const double configured_Hz = s.track.max_frequency_Hz;
  const std::vector<double> cutoffs = swept_cutoffs_Hz(kCutoffs_Hz, configured_Hz);
  const std::vector<double> run_cutoffs = swept_cutoffs_Hz(kRunCutoffs_Hz, configured_Hz);
  const EstimateBasis basis = estimate_basis(s);
  const wheelset::WheelsetModel ws = wheelset::WheelsetModel::build(s.wheelset, ctx.cache_dir);
  const SleeperPassingEstimate exact =
      estimate(basis, wheel_dynamic_stiffness(ws, s, basis.contact.points[basis.primary].y_wheel_m), basis.exact_track);
  const double d = s.track.sleeper_spacing_m;
  const auto refined = model_track_receptance(with_cutoff(s.track, 1.5 * configured_Hz, true), rail, true, 2, d);

  struct Row {
    double p2p_N[2], first_N[2], receptance_rel[2];
  };
  std::vector<Row> rows(cutoffs.size());
  double worst_p2p_with_residual = exact.peak_to_peak_N();
  const std::size_t runs = 2 * cutoffs.size();
  for (std::size_t i = 0; i < cutoffs.size(); ++i) {
    for (int r = 0; r < 2; ++r) {  // r = 0: with the residual
      simulation::Scenario si = s;
      si.track = with_cutoff(s.track, cutoffs[i], r == 0);
      const SmoothRun run = smooth_run(si, ctx);
      rows[i].p2p_N[r] = peak_to_peak(run);
      rows[i].first_N[r] = 2.0 * std::abs(harmonic(run, d, 1));
      rows[i].receptance_rel[r] = receptance_difference(si.track, rail, refined);
      if (r == 0 && std::abs(rows[i].p2p_N[0] - exact.peak_to_peak_N()) > std::abs(worst_p2p_with_residual - exact.peak_to_peak_N()))
        worst_p2p_with_residual = rows[i].p2p_N[0];
      ctx.progress(0.5 * double(2 * i + r + 1) / double(runs));
    }
  }
  out.measure("worst_rigid_peak_to_peak_with_residual_N", worst_p2p_with_residual, exact.peak_to_peak_N());
  out.report("exact_rail_estimate_rigid_peak_to_peak_N", exact.peak_to_peak_N(), "N");
  out.report("exact_rail_estimate_rigid_first_harmonic_N", exact.amplitude_N(1), "N");

  std::vector<simulation::Signals> reference;
  paper_decks_at(ctx, configured_Hz, true, reference);
  std::vector<DeckAgreement> decks;
  for (std::size_t i = 0; i + 1 < run_cutoffs.size(); ++i) {
    decks.push_back(paper_decks_at(ctx, run_cutoffs[i], true, reference));
    ctx.progress(0.5 + 0.45 * double(i + 1) / double(run_cutoffs.size()));
  }
  const DeckAgreement without = paper_decks_at(ctx, configured_Hz, false, reference);
  ctx.progress(1.0);

  double lowest_within_Hz = configured_Hz;
  for (std::size_t i = decks.size(); i-- > 0;) {
    if (decks[i].peak_relative > kPeakBar || decks[i].rms_relative > kRmsBar) break;
    lowest_within_Hz = run_cutoffs[i];
  }
  out.report("lowest_run_cutoff_within_0.5_percent_peaks_1_percent_rms_Hz", lowest_within_Hz, "Hz");
  out.report("paper_decks_without_residual_at_" + cutoff_name(configured_Hz) + "_peak_difference_rel", without.peak_relative, "-");
  out.report("paper_decks_without_residual_at_" + cutoff_name(configured_Hz) + "_rms_difference_rel", without.rms_relative, "-");
  for (std::size_t i = 0; i < cutoffs.size(); ++i) {
    const std::string c = cutoff_name(cutoffs[i]);
    out.report("rigid_peak_to_peak_at_" + c + "_with_residual_N", rows[i].p2p_N[0], "N");
    out.report("rigid_peak_to_peak_at_" + c + "_without_residual_N", rows[i].p2p_N[1], "N");
    out.report("rigid_first_harmonic_at_" + c + "_with_residual_N", rows[i].first_N[0], "N");
    out.report("rigid_first_harmonic_at_" + c + "_without_residual_N", rows[i].first_N[1], "N");
    out.report("receptance_difference_at_" + c + "_with_residual_rel", rows[i].receptance_rel[0], "-");
    out.report("receptance_difference_at_" + c + "_without_residual_rel", rows[i].receptance_rel[1], "-");
  }
  for (std::size_t i = 0; i < decks.size(); ++i) {
    const std::string c = cutoff_name(run_cutoffs[i]);
    out.report("paper_decks_at_" + c + "_peak_difference_rel", decks[i].peak_relative, "-");
    out.report("paper_decks_at_" + c + "_rms_difference_rel", decks[i].rms_relative, "-");
    out.report_timing("curve_flat_real_time_factor_at_" + c, decks[i].curve_flat_real_time_factor, "x");
    out.note(c + ": largest peak difference " + decks[i].worst);
  }

  harness::Table table{"rail_cutoff",
                       "Against the rail's cut-off: the rigid wheelset's sleeper-passing force on smooth tangent track, the "
                       "rails' point receptance's largest difference from the model at 1.5 times the configured cut-off, and the "
                       "paper's four runs' largest contact-force differences from the configured cut-off (fast path)",
                       {"cut-off [Hz]", "p2p with residual [N]", "p2p without [N]", "1st harmonic with [N]", "1st harmonic without [N]",
                        "receptance diff. with", "receptance diff. without", "runs' peak diff.", "runs' RMS diff."},
                       {}};
  for (std::size_t i = 0; i < cutoffs.size(); ++i) {
    const auto run = std::find(run_cutoffs.begin(), run_cutoffs.end(), cutoffs[i]);
    const std::size_t r = static_cast<std::size_t>(run - run_cutoffs.begin());
    const auto runs_column = [&](double DeckAgreement::*field) {
      return r < decks.size() ? harness::format_number(decks[r].*field) : run_cutoffs.back() == cutoffs[i] ? "(reference)" : "-";
    };
    table.rows.push_back({fixed(cutoffs[i], 0), fixed(rows[i].p2p_N[0], 1), fixed(rows[i].p2p_N[1], 1), fixed(rows[i].first_N[0], 1),
                          fixed(rows[i].first_N[1], 1), harness::format_number(rows[i].receptance_rel[0]),
                          harness::format_number(rows[i].receptance_rel[1]), runs_column(&DeckAgreement::peak_relative),
                          runs_column(&DeckAgreement::rms_relative)});
  }
  out.add_table(std::move(table));

  const auto against_cutoff = [](std::string label, const std::vector<double>& x_Hz, const std::function<double(std::size_t)>& y,
                                  harness::Series::Style style = harness::Series::Style::linespoints) {
    harness::Series series{std::move(label), {}, {}, style};
    for (std::size_t i = 0; i < x_Hz.size(); ++i) series.x.push_back(1e-3 * x_Hz[i]), series.y.push_back(y(i));
    return series;
  };
  harness::Figure force;
  force.name = "sleeper_passing_against_cutoff";
  force.title = "Sleeper-passing force (rigid wheelset, smooth tangent, 150 km/h) against the rail's cut-off";
  force.x_label = "rail modes kept to [kHz]";
  force.y_label = "peak-to-peak vertical force [kN]";
  force.series.push_back(against_cutoff("model, with the residual", cutoffs, [&](std::size_t i) { return 1e-3 * rows[i].p2p_N[0]; }));
  force.series.push_back(against_cutoff("model, without", cutoffs, [&](std::size_t i) { return 1e-3 * rows[i].p2p_N[1]; }));
  force.series.push_back(against_cutoff("estimate, exact periodic rail", cutoffs, [&](std::size_t) { return 1e-3 * exact.peak_to_peak_N(); },
                                          harness::Series::Style::lines));
  out.add_figure(std::move(force));
  harness::Figure receptance;
  receptance.name = "receptance_against_cutoff";
  receptance.title = "Rails' vertical point receptance, 50-1500 Hz: largest relative difference from 1.5 times the configured cut-off";
  receptance.x_label = "rail modes kept to [kHz]";
  receptance.y_label = "max |alpha - alpha_ref| / |alpha_ref|";
  receptance.axes = harness::Figure::Axes::log_y;
  receptance.series.push_back(against_cutoff("with the residual", cutoffs, [&](std::size_t i) { return rows[i].receptance_rel[0]; }));
  receptance.series.push_back(against_cutoff("without", cutoffs, [&](std::size_t i) { return rows[i].receptance_rel[1]; }));
  out.add_figure(std::move(receptance));
  harness::Figure paper_runs;
  paper_runs.name = "paper_runs_against_cutoff";
  paper_runs.title = "The paper's four runs (fast path, residual on): largest contact-force difference from the configured cut-off";
  paper_runs.x_label = "rail modes kept to [kHz]";
  paper_runs.y_label = "relative difference";
  paper_runs.axes = harness::Figure::Axes::log_y;
  const std::vector<double> swept(run_cutoffs.begin(), run_cutoffs.end() - 1);
  paper_runs.series.push_back(against_cutoff("peak", swept, [&](std::size_t i) { return decks[i].peak_relative; }));
  paper_runs.series.push_back(against_cutoff("RMS", swept, [&](std::size_t i) { return decks[i].rms_relative; }));
  paper_runs.series.push_back(against_cutoff("bar: 0.5 % of the peaks", swept, [](std::size_t) { return kPeakBar; }, harness::Series::Style::lines));
  paper_runs.series.push_back(against_cutoff("bar: 1 % RMS", swept, [](std::size_t) { return kRmsBar; }, harness::Series::Style::lines));
  out.add_figure(std::move(paper_runs));
  return out;
}
}  // namespace

harness::CaseTable simulation_sleeper_passing_cases() {
  return {
      {"verification/simulation/sleeper-passing-force",
       "Sleeper-passing force on smooth tangent track against a harmonic balance over the periodic track's receptance",
       false, sleeper_passing_force},
      {"verification/simulation/rail-cutoff-convergence",
       "Sleeper-passing force, rail receptance and the paper's runs against the rail's cut-off, with and without its residual",
       false, rail_cutoff_convergence,
       {"validation/cases/tangent-wheel-flat.toml", "validation/cases/curve-wheel-flat.toml", "validation/cases/curve-corrugation.toml",
        "validation/cases/curve-random-roughness.toml"}},
  };
}

}  // namespace railvv::verification
