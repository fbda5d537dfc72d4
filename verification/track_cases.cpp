// The verification cases of the cyclic track (ids verification/track/...): dispersion and
// orthonormality of the free rail, pinned-pinned frequency, continuous-support limit, static
// deflection, P2 resonance, modal truncation, sleeper-passing frequency. References and tolerances:
// references/verification/track/<name>.csv.
#include "bench/case.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <sstream>
#include <utility>

#include "model/deck/track_deck.hpp"
#include "model/track/coupled_receptance.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track.hpp"
#include "model/track/track_dynamics.hpp"
#include "verification/track_closed_forms.hpp"

namespace railvv::verification {

namespace {

using namespace railvv::track;
using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The configured track: [track] of the user's deck over the paper's defaults (Table 1), read from
// an empty deck of the case so that `bench --deck` reaches it; tangent, as every closed form here is
// for a straight rail.
struct ConfiguredTrack {
  TrackOptions options;
  RailSection rail;
};

ConfiguredTrack configured_track(const harness::CaseContext& ctx, const std::string& name) {
  TrackOptions o = deck::read_track(ctx.parse_deck("", name).root());
  RailSection rail = o.load_rail_section();
  return {std::move(o), std::move(rail)};
}

// The track's foundation per metre of one rail (both rails loaded in phase: half a sleeper per rail).
track_cf::Foundation foundation_per_metre(const TrackOptions& o) {
  const double d = o.sleeper_spacing_m;
  return {o.pad_stiffness_N_per_m / d, o.pad_damping_Ns_per_m / d, 0.5 * o.sleeper_mass_kg / d,
          o.ballast_stiffness_N_per_m / d, o.ballast_damping_Ns_per_m / d};
}

// The closed-form vertical point receptance of the rail on the track's foundation smeared per metre
// (the continuous two-layer model), m/N at f Hz.
std::function<cd(double)> continuous_vertical_receptance(const ConfiguredTrack& t) {
  const track_cf::Beam beam = track_cf::vertical_beam(t.rail);
  const track_cf::Foundation foundation = foundation_per_metre(t.options);
  return [beam, foundation](double f_Hz) {
    const double w = kTwoPi * f_Hz;
    return track_cf::timoshenko_foundation_receptance(beam, foundation.stiffness(w), w, 0.0);
  };
}

// The model's receptance at one position and direction, as a function of f.
struct ModelReceptance {
  ModelReceptance(const Track& track, ReceptancePosition pos, ReceptanceDirection dir,
                  ReceptanceLoading loading = ReceptanceLoading::both_rails) {
    ReceptanceOptions o;
    o.loading = loading;
    const ReceptanceSetup s = receptance_setup(track, o, pos, dir);
    rec = std::make_unique<CoupledReceptance>(track, s.loads, std::vector<AxisProbe>{s.probe});
  }
  cd operator()(double f) const { return rec->solve(f)[0]; }
  std::unique_ptr<CoupledReceptance> rec;
};

harness::Series magnitude_series(const std::string& label, const std::vector<double>& f,
                                 const std::function<cd(double)>& alpha) {
  harness::Series s{label, f, {}};
  for (double x : f) s.y.push_back(std::abs(alpha(x)));
  return s;
}

harness::Figure receptance_figure(std::string name, std::string title) {
  harness::Figure fig;
  fig.name = std::move(name);
  fig.title = std::move(title);
  fig.x_label = "frequency (Hz)";
  fig.y_label = "|receptance| (m/N)";
  fig.axes = harness::Figure::Axes::log_log;
  return fig;
}

// 1. Free cyclic rail.
harness::Outcome free_rail(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack track = configured_track(ctx, "verification/track/free-rail-modes");
  const RailSection& s = track.rail;
  const double L = track.options.sleepers * track.options.sleeper_spacing_m;
  const CyclicRail rail(s, L, track.options.max_frequency_Hz, track.options.rail_modal_damping);
  const double G = s.youngs_modulus_Pa / (2.0 * (1.0 + s.poisson_ratio));
  const track_cf::Beam beams[2] = {
      {s.youngs_modulus_Pa * s.second_moment_lateral_m4, s.shear_coefficient_lateral * G * s.area_m2,
       s.density_kg_per_m3 * s.area_m2, s.density_kg_per_m3 * s.second_moment_lateral_m4},
      track_cf::vertical_beam(s)};
  const double torsion_speed =
      std::sqrt(G * s.torsion_constant_m4 / (s.density_kg_per_m3 * s.polar_moment_m4));
  double worst = 0.0;
  int checked = 0;
  for (const RailMode& m : rail.modes()) {
    if (m.rigid()) continue;
    double ref = 0.0;
    if (m.family == Family::torsion) {
      ref = m.wavenumber_per_m * torsion_speed;
    } else {
      const auto w = track_cf::timoshenko_omegas(beams[index_of(m.family)], m.wavenumber_per_m);
      ref = m.branch == 0 ? w.first : w.second;
    }
    worst = std::max(worst, std::abs(m.omega_rad_s - ref) / ref);
    ++checked;
  }
  out.measure("max_dispersion_rel_error", worst);
  // Mass orthonormality: trapezoidal rule over L (exact for these trigonometric polynomials).
  int n_top = 0;
  for (Family f : kFamilies) n_top = std::max(n_top, rail.max_wavenumber_index(f));
  const int points = 2 * n_top + 16;
  const double dx = L / points;
  Eigen::VectorXd weight(5);
  weight << beams[0].rhoA, beams[1].rhoA, s.density_kg_per_m3 * s.polar_moment_m4, beams[1].rhoI,
      beams[0].rhoI;
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(rail.mode_count(), rail.mode_count());
  ModeShapes phi(rail.mode_count());
  for (int i = 0; i < points; ++i) {
    rail.shapes(i * dx, phi);
    const Eigen::MatrixXd wphi = weight.asDiagonal() * phi.value;
    gram.noalias() += dx * phi.value.transpose() * wphi;
  }
  gram.diagonal().array() -= 1.0;
  out.measure("max_orthonormality_error", gram.cwiseAbs().maxCoeff());
  const auto vertical_10 = track_cf::timoshenko_omegas(beams[1], kTwoPi * 10 / L);
  for (const RailMode& m : rail.modes()) {
    if (m.family == Family::vertical && m.n == 10 && m.branch == 0 && m.parity == Parity::cosine)
      out.measure("vertical_n10_Hz", m.omega_rad_s / kTwoPi, vertical_10.first / kTwoPi);
    if (m.family == Family::vertical && m.n == 0 && m.branch == 1)
      out.measure("vertical_cut_on_Hz", m.omega_rad_s / kTwoPi,
                  std::sqrt(beams[1].kGA / beams[1].rhoI) / kTwoPi);
  }
  out.report("modes_checked", checked, "-");
  out.report("modes_per_rail", rail.mode_count(), "-");
  out.note(rail.summary());
  return out;
}

// 2. Pinned-pinned frequency. The simply supported span is the reference of the rigid-support
// peak and of the Table 1 mid-span peak (the pinned-pinned mode has nodes at the supports, so the
// supports do not shift it); the over-sleeper anti-resonance is not that mode and is checked
// against the infinite Timoshenko beam on periodic discrete supports (track_cf) instead.
harness::Outcome pinned_pinned(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/pinned-pinned");
  const TrackOptions& table1 = configured.options;
  const RailSection& rail = configured.rail;
  const double d = table1.sleeper_spacing_m;
  const track_cf::Beam beam = track_cf::vertical_beam(rail);
  const double f_pp = track_cf::simply_supported_first_Hz(beam, d);
  TrackOptions rigid = table1;
  rigid.pad_stiffness_N_per_m = 1e13;
  rigid.ballast_stiffness_N_per_m = 1e13;
  const Track rigid_track(rigid, Curve{}, rail);
  const Track track(table1, Curve{}, rail);
  const ModelReceptance rigid_mid(rigid_track, ReceptancePosition::mid_span, ReceptanceDirection::vertical);
  const ModelReceptance mid(track, ReceptancePosition::mid_span, ReceptanceDirection::vertical);
  const ModelReceptance over(track, ReceptancePosition::over_sleeper, ReceptanceDirection::vertical);
  // The independent reference: the rail's loss factor is the model's modal damping at resonance.
  const double eta = 2.0 * table1.rail_modal_damping;
  const track_cf::Foundation support = track_cf::support_per_rail(table1);
  auto periodic = [&](double x, int ring_supports = 0) {
    return [&, x, ring_supports](double f) {
      const double w = kTwoPi * f;
      return ring_supports > 0
                 ? track_cf::periodic_support_receptance_ring(beam, eta, d, support.stiffness(w), w, x, x, ring_supports)
                 : track_cf::periodic_support_receptance(beam, eta, d, support.stiffness(w), w, x, x);
    };
  };
  const auto periodic_mid = periodic(0.5 * d), periodic_over = periodic(0.0);
  const auto ring_over = periodic(0.0, table1.sleepers);
  const double lo = 0.7 * f_pp, hi = 1.3 * f_pp;
  auto peak = [&](const std::function<cd(double)>& a) {
    return track_cf::argmax([&](double f) { return std::abs(a(f)); }, lo, hi, 600);
  };
  auto trough = [&](const std::function<cd(double)>& a) {
    return track_cf::argmax([&](double f) { return -std::abs(a(f)); }, lo, hi, 600);
  };
  const double f_rigid = peak(std::cref(rigid_mid));
  const double f_mid = peak(std::cref(mid)), f_over = trough(std::cref(over));
  const double f_mid_ref = peak(periodic_mid), f_over_ref = trough(periodic_over);
  out.measure("rigid_support_pinned_pinned_Hz", f_rigid, f_pp);
  out.measure("table1_mid_span_peak_Hz", f_mid, f_mid_ref);
  out.measure("table1_mid_span_peak_vs_simply_supported_Hz", f_mid, f_pp);
  out.measure("table1_over_sleeper_antiresonance_Hz", f_over, f_over_ref);
  out.report("simply_supported_span_Hz", f_pp, "Hz");
  out.report("periodic_supports_mid_span_peak_Hz", f_mid_ref, "Hz");
  out.report("periodic_supports_over_sleeper_antiresonance_Hz", f_over_ref, "Hz");
  out.report("periodic_supports_over_sleeper_antiresonance_ring_Hz", trough(ring_over), "Hz");
  out.report("over_sleeper_antiresonance_above_simply_supported_span_pct", 100.0 * (f_over / f_pp - 1.0), "%");
  out.report("periodic_supports_antiresonance_above_simply_supported_span_pct", 100.0 * (f_over_ref / f_pp - 1.0), "%");
  out.note("The pinned-pinned mode (wavelength 2d) has nodes at every support, so it is a mode of the "
           "track whatever the pad stiffness: the mid-span peak stays at the simply supported span "
           "frequency, and the mode is not excited by a load over a sleeper. The over-sleeper "
           "anti-resonance is the resonance of the track with the rail held at the loaded sleeper; its "
           "neighbouring supports deflect, so their stiffness (1 GN/m pads, of the order of the span's "
           "48 EI/d^3 = 1.4 GN/m) raises it above the span frequency. The infinite Timoshenko beam on "
           "periodic supports (Floquet receptance method, verification/track_closed_forms.hpp) puts it "
           "at the same frequency as the ring model.");
  auto fig = receptance_figure("pinned_pinned_receptance",
                               "Vertical point receptance, both rails loaded, Table 1 and rigid supports");
  const auto f = log_frequencies(100.0, 3000.0, 300);
  fig.series.push_back(magnitude_series("mid-span, Table 1", f, std::cref(mid)));
  fig.series.push_back(magnitude_series("over sleeper, Table 1", f, std::cref(over)));
  fig.series.push_back(magnitude_series("mid-span, infinite beam on periodic supports", f, periodic_mid));
  fig.series.push_back(magnitude_series("over sleeper, infinite beam on periodic supports", f, periodic_over));
  fig.series.push_back(magnitude_series("mid-span, rigid supports", f, std::cref(rigid_mid)));
  out.add_figure(std::move(fig));
  return out;
}

// 3. Continuous-support limit.
harness::Outcome continuous_limit(const harness::CaseContext& ctx) {
  harness::Outcome out;
  constexpr int factor = 8;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/continuous-limit");
  TrackOptions o = track_cf::smeared_supports(factor, configured.options);
  o.rail_modal_damping = 0.0;  // the closed form has no rail damping
  const Track track(o, Curve{}, configured.rail);
  const ModelReceptance model(track, ReceptancePosition::mid_span, ReceptanceDirection::vertical);
  const auto closed = continuous_vertical_receptance(configured);
  const auto f = log_frequencies(50.0, 1500.0, 300);
  double worst = 0.0, worst_f = 0.0;
  for (double x : f) {
    const double e = std::abs(model(x) - closed(x)) / std::abs(closed(x));
    if (e > worst) worst = e, worst_f = x;
  }
  out.measure("max_rel_deviation_50_1500Hz", worst);
  out.report("frequency_of_max_deviation_Hz", worst_f, "Hz");
  out.report("smeared_support_spacing_m", o.sleeper_spacing_m, "m");
  auto fig = receptance_figure("continuous_limit", "Smeared supports vs Timoshenko beam on continuous foundation");
  fig.series.push_back(magnitude_series("model, supports every " + std::to_string(o.sleeper_spacing_m) + " m", f, std::cref(model)));
  fig.series.push_back(magnitude_series("closed form, continuous foundation", f, closed));
  out.add_figure(std::move(fig));
  return out;
}

// 4. Static deflection.
harness::Outcome static_deflection(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/static-deflection");
  const track_cf::Beam beam = track_cf::vertical_beam(configured.rail);
  const track_cf::Foundation fnd = foundation_per_metre(configured.options);
  const double s = 1.0 / (1.0 / fnd.pad_stiffness + 1.0 / fnd.ballast_stiffness);
  const double closed = track_cf::timoshenko_foundation_receptance(beam, s, 0.0, 0.0).real();
  const Track dense(track_cf::smeared_supports(8, configured.options), Curve{}, configured.rail);
  const double model = ModelReceptance(dense, ReceptancePosition::mid_span, ReceptanceDirection::vertical)(0.0).real();
  out.measure("smeared_static_receptance_m_per_N", model, closed);
  const Track track(configured.options, Curve{}, configured.rail);
  out.report("table1_mid_span_static_m_per_N",
             ModelReceptance(track, ReceptancePosition::mid_span, ReceptanceDirection::vertical)(0.0).real(), "m/N");
  out.report("table1_over_sleeper_static_m_per_N",
             ModelReceptance(track, ReceptancePosition::over_sleeper, ReceptanceDirection::vertical)(0.0).real(), "m/N");
  out.report("timoshenko_winkler_static_m_per_N", closed, "m/N");
  out.report("euler_bernoulli_boef_static_m_per_N",
             track_cf::euler_bernoulli_static_receptance(beam.EI, s), "m/N");
  out.report("table1_mid_span_deflection_60kN_mm",
             60e3 * 1e3 * ModelReceptance(track, ReceptancePosition::mid_span, ReceptanceDirection::vertical)(0.0).real(), "mm");
  return out;
}

// 5. P2 resonance.
harness::Outcome p2(const harness::CaseContext& ctx) {
  harness::Outcome out;
  // Table 1's wheelset mass per wheel: the P2 check is of the track, the mass a parameter of it.
  constexpr double wheel_mass_kg = 1375.0 / 2.0;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/p2-resonance");
  const Track track(configured.options, Curve{}, configured.rail);
  const ModelReceptance mid(track, ReceptancePosition::mid_span, ReceptanceDirection::vertical);
  const ModelReceptance over(track, ReceptancePosition::over_sleeper, ReceptanceDirection::vertical);
  const auto closed = continuous_vertical_receptance(configured);
  // The P2 peak is a local maximum below the track anti-resonance (~450 Hz), where the force
  // response rises again: search 20-150 Hz.
  const double f_closed = track_cf::p2_resonance_Hz(closed, wheel_mass_kg, 20.0, 150.0);
  const double f_mid = track_cf::p2_resonance_Hz(std::cref(mid), wheel_mass_kg, 20.0, 150.0);
  const double f_over = track_cf::p2_resonance_Hz(std::cref(over), wheel_mass_kg, 20.0, 150.0);
  out.measure("p2_mid_span_Hz", f_mid, f_closed);
  out.report("p2_over_sleeper_Hz", f_over, "Hz");
  out.report("p2_continuous_Hz", f_closed, "Hz");
  harness::Figure fig;
  fig.name = "p2_force_response";
  fig.title = "Wheel (687.5 kg) on track: 1/|alpha_track - 1/(m w^2)|";
  fig.x_label = "frequency (Hz)";
  fig.y_label = "N/m";
  fig.axes = harness::Figure::Axes::log_log;
  const auto f = log_frequencies(20.0, 500.0, 300);
  auto response = [&](const std::function<cd(double)>& a) {
    return [a](double x) {
      const double w = kTwoPi * x;
      return cd(1.0 / std::abs(a(x) - 1.0 / (wheel_mass_kg * w * w)));
    };
  };
  fig.series.push_back(magnitude_series("discrete, mid-span", f, response(std::cref(mid))));
  fig.series.push_back(magnitude_series("discrete, over sleeper", f, response(std::cref(over))));
  fig.series.push_back(magnitude_series("continuous closed form", f, response(closed)));
  out.add_figure(std::move(fig));
  return out;
}

// 6. Modal truncation.
harness::Outcome truncation(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/modal-truncation");
  // The configured cut-off (default 8 kHz) against 1.5 times it (12 kHz).
  auto worst_change = [&](bool residual) {
    TrackOptions lo = configured.options, hi = configured.options;
    lo.residual_flexibility = hi.residual_flexibility = residual;
    hi.max_frequency_Hz = 1.5 * lo.max_frequency_Hz;
    const Track a(lo, Curve{}, configured.rail), b(hi, Curve{}, configured.rail);
    const auto f = log_frequencies(10.0, 1500.0, 250);
    double worst = 0.0;
    for (auto pos : {ReceptancePosition::mid_span, ReceptancePosition::over_sleeper})
      for (auto dir : {ReceptanceDirection::vertical, ReceptanceDirection::lateral}) {
        const ModelReceptance ra(a, pos, dir), rb(b, pos, dir);
        for (double x : f) worst = std::max(worst, std::abs(ra(x) - rb(x)) / std::abs(rb(x)));
      }
    return worst;
  };
  out.measure("max_rel_change_8_to_12kHz", worst_change(true));
  out.report("max_rel_change_without_residual_flexibility", worst_change(false), "-");
  out.note("The default model adds the quasi-static (and omega^2) flexibility of the modes above the "
           "cut-off; without it the point receptance of the Timoshenko rail converges only as 1/k_max.");
  return out;
}

// 7. Sleeper passing.
harness::Outcome sleeper_passing(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/sleeper-passing");
  TrackOptions o = configured.options;
  o.max_frequency_Hz = 1500.0;  // the validity range of the track model; keeps the step cheap
  const Track track(o, Curve{}, configured.rail);
  const TrackDynamics dyn(track);
  const double V = 150.0 / 3.6, load_N = 60e3, z_head = configured.rail.head_top_offset_m();
  const double dt = dyn.stable_time_step_s();
  const double ramp_s = 0.05, settle_s = 0.25, record_s = ctx.quick ? 0.2 : 0.4;
  TrackState s = dyn.rest_state();
  std::vector<double> t_rec, w_rec;
  for (double t = 0.0; t < ramp_s + settle_s + record_s; t += dt) {
    const double F = -load_N * std::min(1.0, t / ramp_s);  // downwards on both rails, in phase
    std::array<Eigen::VectorXd, 2> Q;
    for (Side side : kSides)
      Q[geometry::index(side)] = track.generalised_force(side, V * t * track.rail_length_factor(side),
                                                   {0.0, z_head}, {0.0, 0.0, F});
    dyn.step(s, dt, Q);
    if (t >= ramp_s + settle_s) {
      t_rec.push_back(t);
      w_rec.push_back(track.point(Side::outer, V * t, {0.0, z_head}, s.q[0], s.qdot[0], V).displacement_m(2));
    }
  }
  // Peak of the Hann-windowed spectrum of the deflection under the load (mean removed).
  double mean = 0.0;
  for (double w : w_rec) mean += w / w_rec.size();
  const std::size_t n = w_rec.size();
  auto spectrum = [&](double f) {
    cd sum(0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double hann = 0.5 - 0.5 * std::cos(kTwoPi * i / (n - 1));
      sum += hann * (w_rec[i] - mean) * std::polar(1.0, -kTwoPi * f * t_rec[i]);
    }
    return std::abs(sum);
  };
  const double f_ref = V / o.sleeper_spacing_m;
  const double f_peak = track_cf::argmax(spectrum, 0.5 * f_ref, 1.5 * f_ref, 200);
  out.measure("sleeper_passing_Hz", f_peak, f_ref);
  const auto [lo, hi] = std::minmax_element(w_rec.begin(), w_rec.end());
  out.report("deflection_variation_um", (*hi - *lo) * 1e6, "um");
  out.report("mean_deflection_mm", mean * 1e3, "mm");
  out.report("time_step_s", dt, "s");
  harness::Figure fig;
  fig.name = "deflection_under_load";
  fig.title = "Rail deflection under a 60 kN load moving at 150 km/h";
  fig.x_label = "time (s)";
  fig.y_label = "w_z (mm)";
  harness::Series series{"outer rail, under the load", {}, {}};
  for (std::size_t i = 0; i < n; i += 4) {
    series.x.push_back(t_rec[i]);
    series.y.push_back(w_rec[i] * 1e3);
  }
  fig.series.push_back(std::move(series));
  out.add_figure(std::move(fig));
  return out;
}

}  // namespace

harness::CaseTable track_cases() {
  return {
      {"verification/track/free-rail-modes", "Free cyclic rail: Timoshenko dispersion and mass orthonormality", true, free_rail},
      {"verification/track/pinned-pinned", "Pinned-pinned frequency against the simply supported Timoshenko span", true, pinned_pinned},
      {"verification/track/continuous-limit", "Smeared supports against the Timoshenko beam on a continuous foundation", true, continuous_limit},
      {"verification/track/static-deflection", "Static deflection against the Timoshenko beam on elastic foundation", true, static_deflection},
      {"verification/track/p2-resonance", "P2 resonance: discrete track against the continuous two-layer model", true, p2},
      {"verification/track/modal-truncation", "Modal truncation: cut-off 8 to 12 kHz", true, truncation},
      {"verification/track/sleeper-passing", "Sleeper-passing frequency under a moving constant load", true, sleeper_passing},
  };
}

}  // namespace railvv::verification
