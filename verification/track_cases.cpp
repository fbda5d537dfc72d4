// The verification cases of the cyclic track (ids verification/track/...): dispersion and
// orthonormality of the free rail, pinned-pinned frequency, continuous-support limit, static
// deflection, P2 resonance, modal truncation, sleeper-passing frequency. References and tolerances:
// references/verification/track/<name>.csv. The frequency-domain ones (pinned-pinned to modal
// truncation) also judge another code's receptances or the frequencies it locates on them
// (docs/external-results.md): each declares its request and reads them through ctx.results.
#include "bench/case.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

#include "model/deck/track_deck.hpp"
#include "model/deck/track_deck_writer.hpp"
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
  ModelReceptance(const Track& track, ReceptancePosition pos, geometry::Direction dir,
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

// What the frequency-domain track cases ask of another code (docs/external-results.md) and how
// they read it: decks of the scenarios, receptances as real and imaginary parts on a grid, or the
// frequencies the case locates on them. railvv's own tables come from the same functions.

// One receptance a results file carries: both rails loaded in phase, point response.
struct Probe {
  ReceptancePosition position;
  geometry::Direction direction;
  std::string name() const { return std::string(to_string(position)) + "_" + geometry::name(direction); }
};

const std::string kBothRails =
    "point receptance, both rails loaded in phase by equal unit forces (vertical: along +Z_T at the top of the "
    "rail head on the rail axis; lateral: along +Y_T at the gauge point, 14 mm below the top), the displacement "
    "of the loaded point of the outer rail along the force, time factor e^{i omega t} (docs/conventions.md#receptances)";

// How far two correct codes of this track model may differ on what the cases read: the tolerances
// of the code-to-code comparison with railvv's own results (docs/external-results.md#code-to-code-comparison).
// Both codes compute the same scenario, so what separates them is the discretisation of the rail
// (railvv: cyclic-rail modes to the cut-off with residual flexibility; another code: its mesh) and,
// for a located frequency, the search; a 5 % change is another model, not another discretisation.
const harness::CodeToCodeTolerance kLocatedFrequency{
    0.01, 0.0,
    "1 %: located to 1e-6 (the request) on the same rail and supports; what remains is each code's rail "
    "discretisation, which moves railvv's receptances 0.05 % from an 8 to a 12 kHz cut-off (modal-truncation) and "
    "leaves its rigid-support pinned-pinned peak 0.01 % from the simply supported span; 1 % is twenty times that "
    "and a third of the 3 % the pinned-pinned case allows the model"};
const harness::CodeToCodeTolerance kStaticReceptance{
    0.01, 0.0,
    "1 %: the static receptance of the same rail and supports; a modal code needs the flexibility of the modes "
    "above its cut-off (without railvv's residual flexibility its receptances change 20 % from an 8 to a 12 kHz "
    "cut-off); with it what remains is the rail discretisation, within the 1 % the static-deflection case allows "
    "the smeared track against its closed form"};
const harness::CodeToCodeTolerance kReceptanceCurve{
    0.02, 0.0,
    "2 % of railvv's largest |value| over the range (a real or imaginary part crosses zero): the same scenario on "
    "the same grid; what remains is each code's rail discretisation (railvv's receptances move 0.05 % from an 8 "
    "to a 12 kHz cut-off, the 1 % the modal-truncation case allows); two codes each within 1 % of the converged "
    "receptance differ by 2 % at most"};

std::string position_text(ReceptancePosition p) {
  return p == ReceptancePosition::mid_span ? "at mid-span (x = d/2 from a sleeper)" : "over a sleeper (x = 0)";
}

// A scenario deck: `options` with every key written out, the rail section beside it.
harness::ExportedScenario track_scenario(const std::string& deck_name, const TrackOptions& options, const std::string& what) {
  const std::string rail = options.rail_file.filename().string();
  return {deck_name, "# " + what + "\n" + deck::track_deck_text(options, rail), what, {{options.rail_file, rail}}};
}

harness::ResultsFile receptance_file(const std::string& name, const std::string& scenario, const harness::ResultsGrid& grid,
                                     const std::vector<Probe>& probes) {
  harness::ResultsFile file{name, scenario, "a row per frequency of the grid", {{"f", "Hz", "Hz", "frequency"}}, grid};
  for (const Probe& p : probes) {
    const std::string what = std::string(geometry::name(p.direction)) + " " + kBothRails + ", " + position_text(p.position);
    file.columns.push_back({p.name() + "_real", "m_per_N", "m/N", "real part of the " + what, kReceptanceCurve});
    file.columns.push_back({p.name() + "_imag", "m_per_N", "m/N", "imaginary part of the " + what, kReceptanceCurve});
  }
  return file;
}

// railvv's receptances on the file's requested grid.
harness::ResultsTable model_receptance_table(const Track& track, const harness::ResultsFile& file,
                                             const std::vector<Probe>& probes) {
  harness::ResultsTable table;
  const std::vector<double> f = file.grid->values();
  table.add_column("f_Hz", f);
  for (const Probe& p : probes) {
    const ModelReceptance model(track, p.position, p.direction);
    std::vector<double> re, im;
    for (double x : f) {
      const cd a = model(x);
      re.push_back(a.real());
      im.push_back(a.imag());
    }
    table.add_column(p.name() + "_real_m_per_N", std::move(re));
    table.add_column(p.name() + "_imag_m_per_N", std::move(im));
  }
  return table;
}

std::vector<cd> receptance_of(const harness::ResultsTable& table, const Probe& p) {
  const std::vector<double>& re = table.column(p.name() + "_real_m_per_N");
  const std::vector<double>& im = table.column(p.name() + "_imag_m_per_N");
  std::vector<cd> a(re.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = {re[i], im[i]};
  return a;
}

harness::ResultsTable one_row(std::initializer_list<std::pair<std::string, double>> values) {
  harness::ResultsTable table;
  for (const auto& [header, v] : values) table.add_column(header, {v});
  return table;
}

// The label of the curve the case judges in its figures.
std::string judged_label(const harness::CaseContext& ctx, const std::string& model_label) {
  return ctx.external() ? "supplied results" : model_label;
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
TrackOptions rigid_supports(TrackOptions o) {
  o.pad_stiffness_N_per_m = 1e13;
  o.ballast_stiffness_N_per_m = 1e13;
  return o;
}

// The window the peaks are searched in: [0.7, 1.3] times the simply supported span's frequency.
std::pair<double, double> pinned_pinned_window(const ConfiguredTrack& t) {
  const double f_pp = track_cf::simply_supported_first_Hz(track_cf::vertical_beam(t.rail), t.options.sleeper_spacing_m);
  return {0.7 * f_pp, 1.3 * f_pp};
}

harness::ResultsRequest pinned_pinned_request(const harness::CaseContext& ctx) {
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/pinned-pinned");
  const auto [lo, hi] = pinned_pinned_window(configured);
  const std::string window = " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] Hz (0.7 to 1.3 times the "
                             "simply supported span's first frequency), to 1e-6 relative or better";
  const std::string vertical = "vertical " + kBothRails;
  harness::ResultsRequest r;
  r.summary = "The pinned-pinned peak of the vertical point receptance at mid-span on rigid and on the configured "
              "supports, and the anti-resonance over a sleeper, against the simply supported Timoshenko span and the "
              "infinite Timoshenko beam on periodic supports.";
  r.scenarios = {track_scenario("track.toml", configured.options, "the configured track (default Table 1)"),
                 track_scenario("track_rigid.toml", rigid_supports(configured.options),
                                "the configured track with pads and ballast 1e13 N/m (rigid supports)")};
  r.files = {{"track_rigid_peaks.csv", "track_rigid.toml", "one row",
              {{"mid_span_peak", "Hz", "Hz", "frequency of the largest |receptance| of the " + vertical + ", at mid-span," + window,
                kLocatedFrequency}}},
             {"track_peaks.csv", "track.toml", "one row",
              {{"mid_span_peak", "Hz", "Hz", "frequency of the largest |receptance| of the " + vertical + ", at mid-span," + window,
                kLocatedFrequency},
               {"over_sleeper_antiresonance", "Hz", "Hz",
                "frequency of the smallest |receptance| of the " + vertical + ", over a sleeper," + window, kLocatedFrequency}}}};
  return r;
}

// railvv's receptances of the pinned-pinned case (kept for its figure).
struct PinnedPinnedModel {
  PinnedPinnedModel(const ConfiguredTrack& t)
      : rigid_track(rigid_supports(t.options), Curve{}, t.rail),
        track(t.options, Curve{}, t.rail),
        rigid_mid(rigid_track, ReceptancePosition::mid_span, geometry::Direction::vertical),
        mid(track, ReceptancePosition::mid_span, geometry::Direction::vertical),
        over(track, ReceptancePosition::over_sleeper, geometry::Direction::vertical) {}
  Track rigid_track, track;
  ModelReceptance rigid_mid, mid, over;
};

harness::Outcome pinned_pinned(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/pinned-pinned");
  const TrackOptions& table1 = configured.options;
  const RailSection& rail = configured.rail;
  const double d = table1.sleeper_spacing_m;
  const track_cf::Beam beam = track_cf::vertical_beam(rail);
  const double f_pp = track_cf::simply_supported_first_Hz(beam, d);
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
  // Named, not a structured binding: a lambda may not capture a binding before C++20 (clang).
  const auto window = pinned_pinned_window(configured);
  const double lo = window.first, hi = window.second;
  auto peak = [&](const std::function<cd(double)>& a) {
    return track_cf::argmax([&](double f) { return std::abs(a(f)); }, lo, hi, 600);
  };
  auto trough = [&](const std::function<cd(double)>& a) {
    return track_cf::argmax([&](double f) { return -std::abs(a(f)); }, lo, hi, 600);
  };
  std::optional<PinnedPinnedModel> model;
  const harness::ResultTables results = ctx.results([&] {
    model.emplace(configured);
    return harness::ResultTables{
        {"track_rigid_peaks.csv", one_row({{"mid_span_peak_Hz", peak(std::cref(model->rigid_mid))}})},
        {"track_peaks.csv", one_row({{"mid_span_peak_Hz", peak(std::cref(model->mid))},
                                     {"over_sleeper_antiresonance_Hz", trough(std::cref(model->over))}})}};
  });
  const double f_rigid = results.at("track_rigid_peaks.csv").value("mid_span_peak_Hz");
  const double f_mid = results.at("track_peaks.csv").value("mid_span_peak_Hz");
  const double f_over = results.at("track_peaks.csv").value("over_sleeper_antiresonance_Hz");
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
  if (ctx.external()) return out;  // the supplied results are frequencies: no curve to draw
  auto fig = receptance_figure("pinned_pinned_receptance",
                               "Vertical point receptance, both rails loaded, Table 1 and rigid supports");
  const auto f = log_frequencies(100.0, 3000.0, 300);
  fig.series.push_back(magnitude_series("mid-span, Table 1", f, std::cref(model->mid)));
  fig.series.push_back(magnitude_series("over sleeper, Table 1", f, std::cref(model->over)));
  fig.series.push_back(magnitude_series("mid-span, infinite beam on periodic supports", f, periodic_mid));
  fig.series.push_back(magnitude_series("over sleeper, infinite beam on periodic supports", f, periodic_over));
  fig.series.push_back(magnitude_series("mid-span, rigid supports", f, std::cref(model->rigid_mid)));
  out.add_figure(std::move(fig));
  return out;
}

// 3. Continuous-support limit.
const Probe kMidSpanVertical{ReceptancePosition::mid_span, geometry::Direction::vertical};

TrackOptions continuous_limit_track(const ConfiguredTrack& t) {
  TrackOptions o = track_cf::smeared_supports(8, t.options);
  o.rail_modal_damping = 0.0;  // the closed form has no rail damping
  return o;
}

harness::ResultsRequest continuous_limit_request(const harness::CaseContext& ctx) {
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/continuous-limit");
  harness::ResultsRequest r;
  r.summary = "The vertical point receptance at mid-span of the track with its supports smeared (8 times as many, each "
              "with 1/8 of the values) and no rail damping, against the Timoshenko beam on the continuous two-layer "
              "foundation, 50-1500 Hz.";
  r.scenarios = {track_scenario("track_smeared_undamped.toml", continuous_limit_track(configured),
                                "the configured track with 8 times the sleepers at 1/8 of the spacing, each with 1/8 of "
                                "the pad, sleeper and ballast values, rail modal damping 0")};
  r.files = {receptance_file("receptance.csv", "track_smeared_undamped.toml",
                             {harness::ResultsGrid::Spacing::logarithmic, 50.0, 1500.0, 300}, {kMidSpanVertical})};
  return r;
}

harness::Outcome continuous_limit(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/continuous-limit");
  const TrackOptions o = continuous_limit_track(configured);
  const harness::ResultsRequest request = continuous_limit_request(ctx);
  const harness::ResultsFile& file = request.file("receptance.csv");
  const harness::ResultTables results = ctx.results([&] {
    const Track track(o, Curve{}, configured.rail);
    return harness::ResultTables{{file.name, model_receptance_table(track, file, {kMidSpanVertical})}};
  });
  const harness::ResultsTable& table = results.at(file.name);
  const std::vector<double>& f = table.column("f_Hz");
  const std::vector<cd> alpha = receptance_of(table, kMidSpanVertical);
  const auto closed = continuous_vertical_receptance(configured);
  double worst = 0.0, worst_f = 0.0;
  harness::Series judged{judged_label(ctx, "model, supports every " + std::to_string(o.sleeper_spacing_m) + " m"), {}, {}};
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!file.grid->covers(f[i])) continue;
    const double e = std::abs(alpha[i] - closed(f[i])) / std::abs(closed(f[i]));
    if (e > worst) worst = e, worst_f = f[i];
    judged.x.push_back(f[i]);
    judged.y.push_back(std::abs(alpha[i]));
  }
  out.measure("max_rel_deviation_50_1500Hz", worst);
  out.report("frequency_of_max_deviation_Hz", worst_f, "Hz");
  out.report("smeared_support_spacing_m", o.sleeper_spacing_m, "m");
  auto fig = receptance_figure("continuous_limit", "Smeared supports vs Timoshenko beam on continuous foundation");
  const std::vector<double> closed_f = judged.x;
  fig.series.push_back(std::move(judged));
  fig.series.push_back(magnitude_series("closed form, continuous foundation", closed_f, closed));
  out.add_figure(std::move(fig));
  return out;
}

// 4. Static deflection.
const Probe kOverSleeperVertical{ReceptancePosition::over_sleeper, geometry::Direction::vertical};

harness::ResultsRequest static_deflection_request(const harness::CaseContext& ctx) {
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/static-deflection");
  const std::string statics = "the static (0 Hz) vertical " + kBothRails + ": real, positive";
  harness::ResultsRequest r;
  r.summary = "The static vertical point receptance at mid-span of the track with its supports smeared, against the "
              "Timoshenko beam on a Winkler foundation; the configured track's, reported.";
  r.scenarios = {track_scenario("track_smeared.toml", track_cf::smeared_supports(8, configured.options),
                                "the configured track with 8 times the sleepers at 1/8 of the spacing, each with 1/8 of "
                                "the pad, sleeper and ballast values"),
                 track_scenario("track.toml", configured.options, "the configured track (default Table 1)")};
  r.files = {{"smeared_static.csv", "track_smeared.toml", "one row",
              {{"mid_span_static_receptance", "m_per_N", "m/N", statics + ", at mid-span", kStaticReceptance}}},
             {"track_static.csv", "track.toml", "one row",
              {{"mid_span_static_receptance", "m_per_N", "m/N", statics + ", at mid-span", kStaticReceptance},
               {"over_sleeper_static_receptance", "m_per_N", "m/N", statics + ", over a sleeper", kStaticReceptance}}}};
  return r;
}

harness::Outcome static_deflection(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/static-deflection");
  const track_cf::Beam beam = track_cf::vertical_beam(configured.rail);
  const track_cf::Foundation fnd = foundation_per_metre(configured.options);
  const double s = 1.0 / (1.0 / fnd.pad_stiffness + 1.0 / fnd.ballast_stiffness);
  const double closed = track_cf::timoshenko_foundation_receptance(beam, s, 0.0, 0.0).real();
  const harness::ResultTables results = ctx.results([&] {
    auto statics = [](const Track& t, const Probe& p) { return ModelReceptance(t, p.position, p.direction)(0.0).real(); };
    const Track dense(track_cf::smeared_supports(8, configured.options), Curve{}, configured.rail);
    const Track track(configured.options, Curve{}, configured.rail);
    return harness::ResultTables{
        {"smeared_static.csv", one_row({{"mid_span_static_receptance_m_per_N", statics(dense, kMidSpanVertical)}})},
        {"track_static.csv", one_row({{"mid_span_static_receptance_m_per_N", statics(track, kMidSpanVertical)},
                                      {"over_sleeper_static_receptance_m_per_N", statics(track, kOverSleeperVertical)}})}};
  });
  const harness::ResultsTable& table1 = results.at("track_static.csv");
  out.measure("smeared_static_receptance_m_per_N", results.at("smeared_static.csv").value("mid_span_static_receptance_m_per_N"),
              closed);
  out.report("table1_mid_span_static_m_per_N", table1.value("mid_span_static_receptance_m_per_N"), "m/N");
  out.report("table1_over_sleeper_static_m_per_N", table1.value("over_sleeper_static_receptance_m_per_N"), "m/N");
  out.report("timoshenko_winkler_static_m_per_N", closed, "m/N");
  out.report("euler_bernoulli_boef_static_m_per_N",
             track_cf::euler_bernoulli_static_receptance(beam.EI, s), "m/N");
  out.report("table1_mid_span_deflection_60kN_mm", 60e3 * 1e3 * table1.value("mid_span_static_receptance_m_per_N"), "mm");
  return out;
}

// 5. P2 resonance.
// Table 1's wheelset mass per wheel: the P2 check is of the track, the mass a parameter of it.
constexpr double kP2WheelMass_kg = 1375.0 / 2.0;
// The P2 peak is a local maximum below the track anti-resonance (~450 Hz), where the force
// response rises again: search 20-150 Hz.
constexpr double kP2From_Hz = 20.0, kP2To_Hz = 150.0;

harness::ResultsRequest p2_request(const harness::CaseContext& ctx) {
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/p2-resonance");
  const std::string p2 = "frequency in [20, 150] Hz of the largest 1/|alpha(f) - 1/(m omega^2)|, m = 687.5 kg (a rigid "
                         "wheel on the rail, rigid contact), to 1e-6 relative or better; alpha the vertical " + kBothRails;
  harness::ResultsRequest r;
  r.summary = "The P2 resonance of a 687.5 kg wheel on the configured track at mid-span, against the same peak on the "
              "Timoshenko beam on the continuous two-layer foundation; over a sleeper, reported.";
  r.scenarios = {track_scenario("track.toml", configured.options, "the configured track (default Table 1)")};
  r.files = {{"p2.csv", "track.toml", "one row",
              {{"p2_mid_span", "Hz", "Hz", p2 + ", at mid-span", kLocatedFrequency},
               {"p2_over_sleeper", "Hz", "Hz", p2 + ", over a sleeper", kLocatedFrequency}}}};
  return r;
}

// railvv's receptances of the P2 case (kept for its figure).
struct P2Model {
  explicit P2Model(const ConfiguredTrack& t)
      : track(t.options, Curve{}, t.rail),
        mid(track, ReceptancePosition::mid_span, geometry::Direction::vertical),
        over(track, ReceptancePosition::over_sleeper, geometry::Direction::vertical) {}
  Track track;
  ModelReceptance mid, over;
};

harness::Outcome p2(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/p2-resonance");
  const auto closed = continuous_vertical_receptance(configured);
  const double f_closed = track_cf::p2_resonance_Hz(closed, kP2WheelMass_kg, kP2From_Hz, kP2To_Hz);
  std::optional<P2Model> model;
  const harness::ResultTables results = ctx.results([&] {
    model.emplace(configured);
    return harness::ResultTables{
        {"p2.csv", one_row({{"p2_mid_span_Hz", track_cf::p2_resonance_Hz(std::cref(model->mid), kP2WheelMass_kg, kP2From_Hz, kP2To_Hz)},
                            {"p2_over_sleeper_Hz",
                             track_cf::p2_resonance_Hz(std::cref(model->over), kP2WheelMass_kg, kP2From_Hz, kP2To_Hz)}})}};
  });
  out.measure("p2_mid_span_Hz", results.at("p2.csv").value("p2_mid_span_Hz"), f_closed);
  out.report("p2_over_sleeper_Hz", results.at("p2.csv").value("p2_over_sleeper_Hz"), "Hz");
  out.report("p2_continuous_Hz", f_closed, "Hz");
  if (ctx.external()) return out;  // the supplied results are frequencies: no curve to draw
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
      return cd(1.0 / std::abs(a(x) - 1.0 / (kP2WheelMass_kg * w * w)));
    };
  };
  fig.series.push_back(magnitude_series("discrete, mid-span", f, response(std::cref(model->mid))));
  fig.series.push_back(magnitude_series("discrete, over sleeper", f, response(std::cref(model->over))));
  fig.series.push_back(magnitude_series("continuous closed form", f, response(closed)));
  out.add_figure(std::move(fig));
  return out;
}

// 6. Modal truncation: the configured cut-off (default 8 kHz) against 1.5 times it (12 kHz).
const std::vector<Probe> kTruncationProbes{{ReceptancePosition::mid_span, geometry::Direction::vertical},
                                           {ReceptancePosition::mid_span, geometry::Direction::lateral},
                                           {ReceptancePosition::over_sleeper, geometry::Direction::vertical},
                                           {ReceptancePosition::over_sleeper, geometry::Direction::lateral}};

// The nominal and the refined track, residual flexibility as given.
std::pair<TrackOptions, TrackOptions> truncation_tracks(const ConfiguredTrack& t, bool residual) {
  TrackOptions lo = t.options, hi = t.options;
  lo.residual_flexibility = hi.residual_flexibility = residual;
  hi.max_frequency_Hz = 1.5 * lo.max_frequency_Hz;
  return {lo, hi};
}

harness::ResultsRequest truncation_request(const harness::CaseContext& ctx) {
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/modal-truncation");
  const auto [lo, hi] = truncation_tracks(configured, true);
  const harness::ResultsGrid grid{harness::ResultsGrid::Spacing::logarithmic, 10.0, 1500.0, 250};
  harness::ResultsRequest r;
  r.summary = "The convergence of the code's own discretisation: point receptances at mid-span and over a sleeper, "
              "vertical and lateral, 10-1500 Hz, at its nominal and at a refined discretisation (railvv: rail modes to "
              "1.5 times the cut-off); the largest relative change. Say in the manifest's notes how the code refined.";
  r.scenarios = {track_scenario("track.toml", lo, "the configured track (default Table 1), residual flexibility on"),
                 track_scenario("track_refined.toml", hi, "the same with the rail modes kept to 1.5 times the cut-off")};
  r.files = {receptance_file("receptance.csv", "track.toml", grid, kTruncationProbes),
             receptance_file("receptance_refined.csv", "track_refined.toml", grid, kTruncationProbes)};
  r.files[1].grid_of = "receptance.csv";
  return r;
}

harness::ResultTables truncation_tables(const ConfiguredTrack& configured, const harness::ResultsRequest& request,
                                        bool residual) {
  const auto [lo, hi] = truncation_tracks(configured, residual);
  const Track a(lo, Curve{}, configured.rail), b(hi, Curve{}, configured.rail);
  return {{"receptance.csv", model_receptance_table(a, request.file("receptance.csv"), kTruncationProbes)},
          {"receptance_refined.csv", model_receptance_table(b, request.file("receptance_refined.csv"), kTruncationProbes)}};
}

// The largest |alpha - alpha_refined| / |alpha_refined| over the probes and the grid's range.
double max_rel_change(const harness::ResultTables& t, const harness::ResultsGrid& grid) {
  const harness::ResultsTable &a = t.at("receptance.csv"), &b = t.at("receptance_refined.csv");
  const std::vector<double>& f = a.column("f_Hz");
  double worst = 0.0;
  for (const Probe& p : kTruncationProbes) {
    const std::vector<cd> ra = receptance_of(a, p), rb = receptance_of(b, p);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (grid.covers(f[i])) worst = std::max(worst, std::abs(ra[i] - rb[i]) / std::abs(rb[i]));
    }
  }
  return worst;
}

harness::Outcome truncation(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const ConfiguredTrack configured = configured_track(ctx, "verification/track/modal-truncation");
  const harness::ResultsRequest request = truncation_request(ctx);
  const harness::ResultsGrid& grid = *request.file("receptance.csv").grid;
  const harness::ResultTables results = ctx.results([&] { return truncation_tables(configured, request, true); });
  out.measure("max_rel_change_8_to_12kHz", max_rel_change(results, grid));
  if (ctx.external()) return out;  // the other quantities are railvv's model's
  out.report("max_rel_change_without_residual_flexibility",
             max_rel_change(truncation_tables(configured, request, false), grid), "-");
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
      {"verification/track/pinned-pinned", "Pinned-pinned frequency against the simply supported Timoshenko span", true, pinned_pinned, {}, pinned_pinned_request},
      {"verification/track/continuous-limit", "Smeared supports against the Timoshenko beam on a continuous foundation", true, continuous_limit, {}, continuous_limit_request},
      {"verification/track/static-deflection", "Static deflection against the Timoshenko beam on elastic foundation", true, static_deflection, {}, static_deflection_request},
      {"verification/track/p2-resonance", "P2 resonance: discrete track against the continuous two-layer model", true, p2, {}, p2_request},
      {"verification/track/modal-truncation", "Modal truncation: cut-off 8 to 12 kHz", true, truncation, {}, truncation_request},
      {"verification/track/sleeper-passing", "Sleeper-passing frequency under a moving constant load", true, sleeper_passing},
  };
}

}  // namespace railvv::verification
