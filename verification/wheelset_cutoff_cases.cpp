// The verification case verification/wheelset/cutoff-convergence: the wheelset's 694 Hz point
// receptance at the outer tread and the coupled corrugation force (validation/cases/
// curve-corrugation.toml, fast integrator) against the modal cut-off wheelset.max_frequency_Hz
// (2, 3, 4.3, 6 kHz), with the shapes at the contact point (contact_shape = "point", the paper's)
// and averaged over the Hertz ellipse ("patch"). References and tolerances:
// references/verification/wheelset/cutoff-convergence.csv.
#include "bench/case.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "bench/number_format.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/excitation/excitation.hpp"
#include "model/simulation/contact_patches.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "model/wheelset/modal_receptance.hpp"
#include "model/wheelset/wheelset_receptance.hpp"

namespace railvv::verification {
namespace {

using geometry::Side;
constexpr const char* kDeck = "validation/cases/curve-corrugation.toml";
constexpr std::array<double, 4> kCutOffs_Hz = {2000.0, 3000.0, 4300.0, 6000.0};
// The run: the deck's start from the steady state, 0.05 s of it left out (as in
// validation/excitation/harmonic-corrugation), then 0.1 s recorded: 69 corrugation periods and 7
// sleeper passings, shorter than the deck's 0.3 s so that the eleven runs take about a minute.
constexpr double kSkip_s = 0.05, kDuration_s = 0.15;

std::vector<double> after(const simulation::Signals& s, const std::string& channel, double skip_s) {
  std::vector<double> v;
  for (std::size_t i = 0; i < s.samples(); ++i)
    if (s.time_s()[i] >= skip_s) v.push_back(s[channel][i]);
  return v;
}

double peak_to_peak(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// The amplitude of the harmonic at f in x: the Hann-windowed discrete Fourier sum at exactly f,
// divided by the window's coherent gain (sum w / 2), so a stationary sine of amplitude A at f reads
// A. The record's other harmonics leak into it through the Hann window's side lobes, which fall as
// 1 / (df T)^3: the nearest sleeper-passing harmonics (69.4 Hz apart, 7 bins of 1 / T) add below
// 1e-3 of their amplitude. The 10th sleeper-passing harmonic falls on f itself (0.6 m = 10 x 60 mm)
// and cannot be told apart: the rigid run, which sees the same sleepers, shows its size.
double harmonic_amplitude(const std::vector<double>& x, double fs_Hz, double f_Hz) {
  const std::size_t n = x.size();
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(n);
  std::complex<double> sum = 0.0;
  double gain = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (static_cast<double>(i) + 0.5) / static_cast<double>(n));
    sum += w * (x[i] - mean) * std::polar(1.0, -2.0 * std::numbers::pi * f_Hz * static_cast<double>(i) / fs_Hz);
    gain += w;
  }
  return 2.0 * std::abs(sum) / gain;
}

struct Point {
  double cut_off_Hz = 0.0;
  bool patch = false;
  int modes = 0;
  std::complex<double> vertical_694, lateral_694;  // point receptances at the outer tread
  wheelset::ContactPatch ellipse;                  // at the outer tread (patch only)
  std::array<double, 2> p2p_N{}, harmonic_N{};     // outer, inner vertical force: peak-to-peak, at V / lambda
  std::array<double, 2> sleeper_N{};               // at V / sleeper spacing
  double wall_s = 0.0;
};

// corrugation = false: the same run on smooth rails (the sleepers' parametric excitation alone).
Point run_point(const harness::CaseContext& ctx, simulation::Scenario s, double cut_off_Hz, bool patch, bool rigid,
                bool corrugation = true) {
  const auto start = std::chrono::steady_clock::now();
  const double f_corrugation = s.run.speed_m_s / s.excitation.wavelength_m, f_sleeper = s.run.speed_m_s / s.track.sleeper_spacing_m;
  if (!corrugation) s.excitation.kind = excitation::ExcitationKind::none;
  s.wheelset.rigid = rigid;
  s.wheelset.max_frequency_Hz = cut_off_Hz;
  s.wheelset.contact_shape = patch ? wheelset::ContactShape::patch : wheelset::ContactShape::point;
  s.run.duration_s = kDuration_s;
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  Point p;
  p.cut_off_Hz = cut_off_Hz;
  p.patch = patch;
  p.modes = model.wheelset_modes();

  // The receptance at rest with the deck's modal damping (the sum verification/wheelset/
  // receptance-direct checks), through the code path of `railvv receptance`.
  const wheelset::WheelsetModel& ws = model.wheelset();
  wheelset::TreadPoint tread = wheelset::tread_point(ws, Side::outer, 0.0);
  if (patch) {
    p.ellipse = simulation::NominalContactPatches(model.contact_table(), Side::outer, 0.5 * s.wheelset.axle_load_N).at(0.0);
    tread.patch = p.ellipse;
  }
  Eigen::MatrixXd probe(2, ws.mode_count());
  probe.row(0) = wheelset::tread_projection(ws, tread, Eigen::Vector3d::UnitZ());
  probe.row(1) = wheelset::tread_projection(ws, tread, Eigen::Vector3d::UnitY());
  const wheelset::ModalDynamics rest = wheelset::ModalDynamics::of(ws, wheelset::FrameMotion{});
  const Eigen::MatrixXcd H = wheelset::ModalReceptance(rest.stiffness, rest.damping).at(694.0, probe, probe.transpose());
  p.vertical_694 = H(0, 0);
  p.lateral_694 = H(1, 1);

  const simulation::SteadyState steady = simulation::solve_steady_state(model);
  simulation::SimulationOptions options;
  options.integrator = simulation::Integrator::fast;
  const simulation::SimulationResult r = simulation::simulate(model, steady.state, options);
  const double fs = r.signals.sample_rate_Hz();
  for (Side w : geometry::kSides) {
    const auto v = after(r.signals, std::string(geometry::name(w)) + "_vertical_N", kSkip_s);
    p.p2p_N[geometry::index(w)] = peak_to_peak(v);
    p.harmonic_N[geometry::index(w)] = harmonic_amplitude(v, fs, f_corrugation);
    p.sleeper_N[geometry::index(w)] = harmonic_amplitude(v, fs, f_sleeper);
  }
  p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

harness::Outcome cutoff_convergence(const harness::CaseContext& ctx) {
  const simulation::Scenario s = deck::read_scenario(ctx.load_deck(kDeck));
  std::vector<Point> points;
  for (bool patch : {false, true})
    for (double f : kCutOffs_Hz) {
      points.push_back(run_point(ctx, s, f, patch, false));
      ctx.progress(points.size() / 11.0);
    }
  const Point rigid = run_point(ctx, s, 4300.0, false, true);
  const Point smooth = run_point(ctx, s, 4300.0, false, false, false), smooth_rigid = run_point(ctx, s, 4300.0, false, true, false);
  ctx.progress(1.0);

  harness::Outcome out;
  harness::Table table{"cutoff_convergence",
                       "694 Hz point receptance at the outer tread (at rest) and the corrugation run's vertical force (" +
                           harness::format_number(kDuration_s - kSkip_s, 2) + " s after " + harness::format_number(kSkip_s, 2) + " s, fast integrator) against the cut-off",
                       {"wheelset", "contact shape", "modes", "Re H_vv 694 Hz (m/N)", "Re H_ll 694 Hz (m/N)", "outer p-p (kN)",
                        "outer 694 Hz amplitude (kN)", "outer 69.4 Hz amplitude (kN)", "inner p-p (kN)", "inner 694 Hz amplitude (kN)",
                        "inner 69.4 Hz amplitude (kN)", "wall (s)"},
                       {}};
  auto row = [&](const Point& p, const std::string& label, const std::string& shape) {
    table.rows.push_back({label, shape, std::to_string(p.modes), harness::format_number(p.vertical_694.real(), 4), harness::format_number(p.lateral_694.real(), 4),
                          harness::format_number(1e-3 * p.p2p_N[0], 4), harness::format_number(1e-3 * p.harmonic_N[0], 4), harness::format_number(1e-3 * p.sleeper_N[0], 4), harness::format_number(1e-3 * p.p2p_N[1], 4),
                          harness::format_number(1e-3 * p.harmonic_N[1], 4), harness::format_number(1e-3 * p.sleeper_N[1], 4), harness::format_number(p.wall_s, 3)});
  };
  std::array<harness::Series, 2> vertical, lateral, p2p, harmonic, sleeper;
  for (const Point& p : points) {
    const std::string shape = p.patch ? "patch" : "point";
    row(p, "flexible, " + harness::format_number(p.cut_off_Hz, 4) + " Hz", shape);
    const std::string tag = shape + "_cut_" + harness::format_number(p.cut_off_Hz, 4) + "Hz";
    out.report(tag + "_vertical_694Hz_real_m_per_N", p.vertical_694.real(), "m/N");
    out.report(tag + "_lateral_694Hz_real_m_per_N", p.lateral_694.real(), "m/N");
    out.report(tag + "_outer_p2p_N", p.p2p_N[0], "N");
    out.report(tag + "_outer_694Hz_amplitude_N", p.harmonic_N[0], "N");
    out.report(tag + "_inner_p2p_N", p.p2p_N[1], "N");
    out.report(tag + "_inner_694Hz_amplitude_N", p.harmonic_N[1], "N");
    const int k = p.patch ? 1 : 0;
    for (auto* series : {&vertical[k], &lateral[k], &p2p[k], &harmonic[k], &sleeper[k]}) {
      series->label = shape;
      series->style = harness::Series::Style::linespoints;
      series->x.push_back(p.cut_off_Hz);
    }
    vertical[k].y.push_back(p.vertical_694.real());
    lateral[k].y.push_back(p.lateral_694.real());
    p2p[k].y.push_back(1e-3 * p.p2p_N[0]);
    harmonic[k].y.push_back(1e-3 * p.harmonic_N[0]);
    sleeper[k].y.push_back(1e-3 * p.sleeper_N[0]);
  }
  row(rigid, "rigid", "point");
  row(smooth, "flexible, 4300 Hz, smooth rails", "point");
  row(smooth_rigid, "rigid, smooth rails", "point");
  for (const auto& [tag, p] : {std::pair<std::string, const Point*>{"rigid", &rigid}, {"smooth_flexible", &smooth}, {"smooth_rigid", &smooth_rigid}}) {
    out.report(tag + "_outer_69Hz_amplitude_N", p->sleeper_N[0], "N");
    out.report(tag + "_inner_69Hz_amplitude_N", p->sleeper_N[1], "N");
    out.report(tag + "_outer_694Hz_amplitude_N", p->harmonic_N[0], "N");
    out.report(tag + "_inner_694Hz_amplitude_N", p->harmonic_N[1], "N");
  }
  out.report("point_cut_4300Hz_outer_69Hz_amplitude_N", points[2].sleeper_N[0], "N");
  out.report("point_cut_4300Hz_inner_69Hz_amplitude_N", points[2].sleeper_N[1], "N");
  out.report("rigid_vertical_694Hz_real_m_per_N", rigid.vertical_694.real(), "m/N");
  out.report("rigid_outer_p2p_N", rigid.p2p_N[0], "N");
  out.report("rigid_inner_p2p_N", rigid.p2p_N[1], "N");
  // The increments from 4.3 to 6 kHz (indices 2 -> 3 for the point, 6 -> 7 for the patch).
  const Point &point_43 = points[2], &point_60 = points[3], &patch_43 = points[6], &patch_60 = points[7];
  const double d_point_v = point_60.vertical_694.real() - point_43.vertical_694.real();
  const double d_patch_v = patch_60.vertical_694.real() - patch_43.vertical_694.real();
  const double d_point_l = point_60.lateral_694.real() - point_43.lateral_694.real();
  const double d_patch_l = patch_60.lateral_694.real() - patch_43.lateral_694.real();
  out.measure("point_vertical_694Hz_increment_4300_to_6000_positive", d_point_v > 0.0 ? 1.0 : 0.0);
  out.measure("patch_vertical_694Hz_increment_4300_to_6000_positive", d_patch_v > 0.0 ? 1.0 : 0.0);
  out.measure("patch_over_point_vertical_694Hz_increment_4300_to_6000", d_patch_v / d_point_v);
  out.measure("patch_over_point_lateral_694Hz_increment_4300_to_6000", d_patch_l / d_point_l);
  out.report("point_vertical_694Hz_increment_4300_to_6000_m_per_N", d_point_v, "m/N");
  out.report("patch_vertical_694Hz_increment_4300_to_6000_m_per_N", d_patch_v, "m/N");
  out.report("point_lateral_694Hz_increment_4300_to_6000_m_per_N", d_point_l, "m/N");
  out.report("patch_lateral_694Hz_increment_4300_to_6000_m_per_N", d_patch_l, "m/N");
  for (int w = 0; w < 2; ++w) {
    const std::string wheel = w == 0 ? "outer" : "inner";
    out.measure("patch_over_point_" + wheel + "_p2p_increment_4300_to_6000",
                (patch_60.p2p_N[w] - patch_43.p2p_N[w]) / (point_60.p2p_N[w] - point_43.p2p_N[w]));
    out.measure("patch_over_point_" + wheel + "_694Hz_amplitude_increment_4300_to_6000",
                (patch_60.harmonic_N[w] - patch_43.harmonic_N[w]) / (point_60.harmonic_N[w] - point_43.harmonic_N[w]));
    out.report("point_" + wheel + "_p2p_change_4300_to_6000_rel", point_60.p2p_N[w] / point_43.p2p_N[w] - 1.0, "-");
    out.report("patch_" + wheel + "_p2p_change_4300_to_6000_rel", patch_60.p2p_N[w] / patch_43.p2p_N[w] - 1.0, "-");
    out.report("point_" + wheel + "_694Hz_amplitude_change_4300_to_6000_rel", point_60.harmonic_N[w] / point_43.harmonic_N[w] - 1.0, "-");
    out.report("patch_" + wheel + "_694Hz_amplitude_change_4300_to_6000_rel", patch_60.harmonic_N[w] / patch_43.harmonic_N[w] - 1.0, "-");
  }
  const Point& default_patch = points[6];
  out.report("patch_a_outer_tread_m", default_patch.ellipse.a_m, "m");
  out.report("patch_b_outer_tread_m", default_patch.ellipse.b_m, "m");
  double wall = rigid.wall_s + smooth.wall_s + smooth_rigid.wall_s;
  for (const Point& p : points) wall += p.wall_s;
  out.report_timing("wall_s", wall, "s");
  out.add_table(std::move(table));

  auto rigid_line = [&](double value, const std::string& label) {
    return harness::Series{label, {kCutOffs_Hz.front(), kCutOffs_Hz.back()}, {value, value}, harness::Series::Style::lines};
  };
  out.add_figure({"receptance_694Hz_vertical", "Vertical point receptance at the outer tread, 694 Hz, against the cut-off",
                  "wheelset.max_frequency_Hz (Hz)", "Re H (m/N)", harness::Figure::Axes::linear,
                  {vertical[0], vertical[1], rigid_line(rigid.vertical_694.real(), "rigid")}, {}});
  out.add_figure({"receptance_694Hz_lateral", "Lateral point receptance at the outer tread, 694 Hz, against the cut-off",
                  "wheelset.max_frequency_Hz (Hz)", "Re H (m/N)", harness::Figure::Axes::linear,
                  {lateral[0], lateral[1], rigid_line(rigid.lateral_694.real(), "rigid")}, {}});
  for (auto& series : p2p) series.label += ", peak-to-peak";
  for (auto& series : harmonic) series.label += ", 694 Hz amplitude";
  for (auto& series : sleeper) series.label += ", 69.4 Hz (sleeper passing) amplitude";
  // The peak-to-peak with its dominant part, the sleeper-passing harmonic; the corrugation's own
  // harmonic, 1 kN, apart on its own scale.
  out.add_figure({"corrugation_force", "Outer vertical contact force on the corrugated curve against the cut-off: peak-to-peak and sleeper passing",
                  "wheelset.max_frequency_Hz (Hz)", "kN", harness::Figure::Axes::linear,
                  {p2p[0], p2p[1], sleeper[0], sleeper[1], rigid_line(1e-3 * rigid.p2p_N[0], "rigid, peak-to-peak"),
                   rigid_line(1e-3 * rigid.sleeper_N[0], "rigid, 69.4 Hz amplitude")},
                  {}});
  out.add_figure({"corrugation_harmonic", "Outer vertical contact force at V / lambda = 694 Hz (Hann-windowed harmonic) against the cut-off",
                  "wheelset.max_frequency_Hz (Hz)", "kN", harness::Figure::Axes::linear,
                  {harmonic[0], harmonic[1], rigid_line(1e-3 * rigid.harmonic_N[0], "rigid, 694 Hz amplitude")},
                  {}});
  out.note("Patch: the Hertz ellipse of the contact table at half of wheelset.axle_load_N; at the outer tread a = " +
           harness::format_number(1e3 * default_patch.ellipse.a_m, 4) + " mm, b = " + harness::format_number(1e3 * default_patch.ellipse.b_m, 4) + " mm.");
  return out;
}

}  // namespace

harness::CaseTable wheelset_cutoff_cases() {
  return {
      {"verification/wheelset/cutoff-convergence",
       "694 Hz point receptance and corrugation force against the wheelset cut-off, shapes at the contact point and over the Hertz ellipse",
       false, cutoff_convergence, {kDeck}},
  };
}

}  // namespace railvv::verification
