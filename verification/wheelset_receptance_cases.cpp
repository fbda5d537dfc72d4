// The verification cases of the wheelset's receptance at its contact points (ids
// verification/wheelset/receptance-...): the modal sum against a direct harmonic FE solve (their
// difference the static residual of the modes above the cut-off), the rigid option against the
// rigid-body closed form, and the n >= 1 peaks at speed against the split eigenfrequencies, with the
// figures of the default wheelset's point receptances around the 694 Hz corrugation frequency.
// References and tolerances: references/verification/wheelset/receptance-*.csv.
#include "bench/case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bench/number_format.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/wheelset/harmonic_field.hpp"
#include "model/wheelset/modal_receptance.hpp"
#include "model/wheelset/wheelset_model.hpp"
#include "model/wheelset/wheelset_receptance.hpp"
#include "verification/wheelset_direct_solve.hpp"
#include "verification/wheelset_eigenfrequencies.hpp"

namespace railvv::verification {
namespace {

using namespace railvv::wheelset;
using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kCorrugation_Hz = 694.0;  // validation/excitation/harmonic-corrugation: 150 km/h over 60 mm

// The paper's running condition: 150 km/h, R = 1000 m, cant 150 mm over 1.5 m between rail centres.
FrameMotion paper_curve_150kmh(const WheelsetOptions& o) {
  return FrameMotion::steady_curve(150.0 / 3.6, 1000.0, std::asin(0.150 / 1.5), o.nominal_radius_m);
}

WheelsetOptions default_options(const harness::CaseContext& ctx) {
  WheelsetOptions o;
  o.section = ctx.reference("wheelsets/trailer_920_s1002.csv");
  return o;
}

// The force directions at the outer tread that the cases load and probe: vertical, lateral.
const std::array<geometry::Direction, 2> kAxes = {geometry::Direction::vertical, geometry::Direction::lateral};

// Probe rows / load columns of the modal model for the two axes at one tread point.
struct TreadProjections {
  Eigen::MatrixXd probe;  // 2 x modes
  Eigen::MatrixXd load;   // modes x 2
};
TreadProjections projections(const WheelsetModel& ws, const TreadPoint& p) {
  TreadProjections t;
  t.probe.resize(2, ws.mode_count());
  for (int k = 0; k < 2; ++k) t.probe.row(k) = tread_projection(ws, p, geometry::unit_vector(kAxes[k]));
  t.load = t.probe.transpose();
  return t;
}

// sum over the kept elastic modes of probe_i load_i / omega_i^2 (the static part the modal sum holds).
Eigen::MatrixXd kept_static_flexibility(const WheelsetModel& ws, const TreadProjections& t) {
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(ws.mode_count());
  for (int i = 0; i < ws.mode_count(); ++i)
    if (!ws.basis().modes[i].rigid) inv(i) = 1.0 / ws.tensors().omega2(i);
  return t.probe * inv.asDiagonal() * t.load;
}

// 20 frequencies from 20 Hz to half the cut-off, away from resonances: 20 Hz, then geometric
// midpoints of the widest gaps between consecutive elastic frequencies.
std::vector<double> test_frequencies(const ModalBasis& b, double f_max_Hz, int count) {
  std::vector<double> f_el;
  for (const auto& m : b.modes)
    if (!m.rigid && m.frequency_Hz < f_max_Hz) f_el.push_back(m.frequency_Hz);
  f_el.push_back(f_max_Hz);
  std::sort(f_el.begin(), f_el.end());
  std::vector<std::pair<double, double>> gaps;  // (log width, midpoint)
  double lower = 40.0;  // above 20 Hz, which is always taken
  for (double f : f_el) {
    if (f > lower * 1.0001) gaps.push_back({std::log(f / lower), std::sqrt(f * lower)});
    lower = std::max(lower, f);
  }
  std::sort(gaps.begin(), gaps.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> out = {20.0};
  for (std::size_t i = 0; i < gaps.size() && static_cast<int>(out.size()) < count; ++i) out.push_back(gaps[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

// The tread point of the outer wheel on the nominal rolling circle, as the direct solve's force.
MeridianForce meridian_force(const TreadPoint& p, geometry::Direction a) { return {p.y_m, p.r_m, std::numbers::pi, geometry::unit_vector(a)}; }

// 1. receptance-direct: the modal sum at rest against a direct harmonic FE solve of the same mesh.

// The cut-offs compared: lower ones, the default model's (kDefaultCutOff) and a higher one.
constexpr std::size_t kDefaultCutOff = 2;
std::array<double, 4> compared_cut_offs_Hz(const WheelsetOptions& o) { return {2000.0, 3000.0, o.max_frequency_Hz, 6000.0}; }

std::vector<WheelsetModel> models_by_cut_off(const harness::CaseContext& ctx, const WheelsetOptions& o,
                                             const std::array<double, 4>& cut_offs_Hz) {
  std::vector<WheelsetModel> models;
  for (double f_cut : cut_offs_Hz) {
    WheelsetOptions oc = o;
    oc.max_frequency_Hz = f_cut;
    models.push_back(WheelsetModel::build(oc, ctx.cache_dir));
    ctx.progress(0.1 * models.size());
  }
  return models;
}

// The direct solve and the default model's modal sum, both loaded and probed at the outer tread
// along kAxes, with the same stiffness-proportional damping: modally beta omega_i^2 = 2 zeta_i
// omega_i, zeta = the deck's default modal damping at the cut-off.
struct DirectComparison {
  double beta_s;
  int harmonics;  // the direct solve's highest: the highest cut-off's, the same load for all
  DirectHarmonicSolve direct;
  TreadPoint p;
  std::vector<MeridianForce> forces;
  Eigen::MatrixXd G_el;   // the direct solve's elastic static flexibility
  TreadProjections t;     // the default model's
  Eigen::MatrixXd G_res;  // the static residual of the modes above the default cut-off
  ModalReceptance modal;
  std::vector<double> freqs;  // the test frequencies
};

DirectComparison direct_comparison(const std::vector<WheelsetModel>& models, const WheelsetOptions& o) {
  const WheelsetModel& ws = models[kDefaultCutOff];
  const ModalBasis& b = ws.basis();
  const double beta = 2.0 * o.modal_damping / (kTwoPi * o.max_frequency_Hz);
  const int harmonics = models.back().basis().highest_harmonic;
  DirectHarmonicSolve direct(b.mesh, b.material, harmonics, beta);
  const TreadPoint p = tread_point(ws, geometry::Side::outer, 0.0);
  const std::vector<MeridianForce> forces = {meridian_force(p, kAxes[0]), meridian_force(p, kAxes[1])};
  const Eigen::MatrixXd G_el = direct.elastic_static_flexibility(forces, forces);
  const TreadProjections t = projections(ws, p);
  const ModalDynamics rest = ModalDynamics::of(ws, FrameMotion{});
  return {beta,
          harmonics,
          std::move(direct),
          p,
          forces,
          G_el,
          t,
          G_el - kept_static_flexibility(ws, t),
          ModalReceptance(rest.stiffness, beta * rest.stiffness),
          test_frequencies(b, 0.5 * o.max_frequency_Hz, 20)};
}

// Each test frequency's rows: the table, the curves of the point receptances, and the direct
// solve at the first test frequency (20 Hz) for the cut-off comparison.
struct TestFrequencyRows {
  harness::Table table;
  std::array<harness::Series, 2> direct_curve, difference, residual;
  Eigen::MatrixXcd H_first;
};

// The modal sum's difference from the direct solve against the static residual at every test
// frequency, for each pair (probe axis i, load axis k): vertical point, lateral point, vertical
// force -> lateral response; its worst excess over the bound is measured per pair.
TestFrequencyRows compare_at_test_frequencies(const harness::CaseContext& ctx, DirectComparison& d, double f_cut_Hz,
                                              harness::Outcome& out) {
  const std::array<std::pair<int, int>, 3> pairs = {{{0, 0}, {1, 1}, {1, 0}}};
  const std::array<std::string, 3> names = {"vertical_point", "lateral_point", "vertical_to_lateral"};
  TestFrequencyRows r;
  r.table = {"direct", "Modal sum (modes below " + harness::format_number(f_cut_Hz) + " Hz) against the direct harmonic solve",
             {"f (Hz)", "pair", "Re H direct (m/N)", "Re H modal (m/N)", "difference (m/N)", "static residual (m/N)",
              "|diff - residual| / sqrt(G_pp G_qq)", "bound (x + eps)/(1 - x)"},
             {}};
  for (int k = 0; k < 2; ++k) {
    r.direct_curve[k] = {std::string(geometry::name(kAxes[k])) + " point, direct FE", {}, {}, harness::Series::Style::points};
    r.difference[k] = {std::string(geometry::name(kAxes[k])) + ": direct - modal", {}, {}, harness::Series::Style::linespoints};
    r.residual[k] = {std::string(geometry::name(kAxes[k])) + ": static residual of the dropped modes", {}, {}, harness::Series::Style::lines};
  }
  std::array<double, 3> worst{0.0, 0.0, 0.0};
  for (std::size_t j = 0; j < d.freqs.size(); ++j) {
    const double f = d.freqs[j], w = kTwoPi * f;
    const Eigen::MatrixXcd Hd = d.direct.receptance(f, d.forces, d.forces);
    if (j == 0) r.H_first = Hd;
    const Eigen::MatrixXcd Hm = d.modal.at(f, d.t.probe, d.t.load);
    const double x = std::pow(f / f_cut_Hz, 2), eps = w * d.beta_s, bound = (x + eps) / (1.0 - x);
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      const auto [i, k] = pairs[q];
      const cd diff = Hd(i, k) - Hm(i, k);
      const double scale = std::sqrt(d.G_res(i, i) * d.G_res(k, k));
      const double excess = std::abs(diff - d.G_res(i, k)) / scale;
      worst[q] = std::max(worst[q], excess / bound);
      r.table.rows.push_back({harness::format_number(f, 5), names[q], harness::format_number(Hd(i, k).real()), harness::format_number(Hm(i, k).real()), harness::format_number(diff.real()),
                              harness::format_number(d.G_res(i, k)), harness::format_number(excess, 3), harness::format_number(bound, 3)});
      if (j == 0) {
        if (q < 2) out.measure(names[q] + "_difference_20Hz_m_per_N", diff.real(), d.G_res(i, k));
        out.report(names[q] + "_static_residual_m_per_N", d.G_res(i, k), "m/N");
      }
      if (i == k) {
        r.direct_curve[i].x.push_back(f);
        r.direct_curve[i].y.push_back(std::abs(Hd(i, i)));
        r.difference[i].x.push_back(f);
        r.difference[i].y.push_back(diff.real());
        r.residual[i].x.push_back(f);
        r.residual[i].y.push_back(d.G_res(i, i));
      }
    }
    ctx.progress(0.4 + 0.5 * (j + 1.0) / d.freqs.size());
  }
  for (std::size_t q = 0; q < pairs.size(); ++q) out.measure(names[q] + "_worst_excess_over_bound", worst[q]);
  return r;
}

// The difference is the residual at every cut-off, and falls as the cut-off rises (20 Hz, vertical
// point); with what the coupled model sees at 694 Hz at each cut-off (the deck's modal damping).
void compare_cut_offs(harness::Outcome& out, const std::vector<WheelsetModel>& models, const std::array<double, 4>& cut_offs_Hz,
                      const DirectComparison& d, const Eigen::MatrixXcd& H_first, const WheelsetOptions& o) {
  std::vector<double> difference_by_cut;
  harness::Table truncation{"truncation_694Hz", "Point receptances at the outer tread at 694 Hz against the cut-off (at rest, modal damping " +
                                                    harness::format_number(o.modal_damping) + "), and the static residual of the modes above it",
                            {"cut-off (Hz)", "modes", "vertical Re (m/N)", "vertical |H| (m/N)", "lateral Re (m/N)", "lateral |H| (m/N)",
                             "vertical residual (m/N)", "lateral residual (m/N)"},
                            {}};
  harness::Series vertical_694{"vertical point, Re H(694 Hz)", {}, {}, harness::Series::Style::linespoints};
  harness::Series lateral_694{"lateral point, Re H(694 Hz)", {}, {}, harness::Series::Style::linespoints};
  harness::Series residual_cut{"vertical point: static residual of the dropped modes", {}, {}, harness::Series::Style::linespoints};
  for (std::size_t c = 0; c < models.size(); ++c) {
    const WheelsetModel& m = models[c];
    const TreadProjections tc = projections(m, d.p);
    const ModalDynamics rc = ModalDynamics::of(m, FrameMotion{});
    const cd diff = H_first(0, 0) - ModalReceptance(rc.stiffness, d.beta_s * rc.stiffness).at(d.freqs.front(), tc.probe, tc.load)(0, 0);
    const double residual_c = d.G_el(0, 0) - kept_static_flexibility(m, tc)(0, 0);
    difference_by_cut.push_back(diff.real());
    const std::string tag = "vertical_point_difference_20Hz_cut_" + harness::format_number(cut_offs_Hz[c], 5) + "Hz_m_per_N";
    if (c != kDefaultCutOff) out.measure(tag, diff.real(), residual_c);
    out.report("modes_below_" + harness::format_number(cut_offs_Hz[c], 5) + "Hz", m.mode_count(), "-");
    const ModalDynamics dc = ModalDynamics::of(m, FrameMotion{});
    const Eigen::MatrixXcd H694 = ModalReceptance(dc.stiffness, dc.damping).at(kCorrugation_Hz, tc.probe, tc.load);
    const Eigen::MatrixXd residual_694 = d.G_el - kept_static_flexibility(m, tc);
    truncation.rows.push_back({harness::format_number(cut_offs_Hz[c], 5), std::to_string(m.mode_count()), harness::format_number(H694(0, 0).real(), 4),
                               harness::format_number(std::abs(H694(0, 0)), 4), harness::format_number(H694(1, 1).real(), 4), harness::format_number(std::abs(H694(1, 1)), 4),
                               harness::format_number(residual_694(0, 0), 4), harness::format_number(residual_694(1, 1), 4)});
    vertical_694.x.push_back(cut_offs_Hz[c]);
    vertical_694.y.push_back(H694(0, 0).real());
    lateral_694.x.push_back(cut_offs_Hz[c]);
    lateral_694.y.push_back(H694(1, 1).real());
    residual_cut.x.push_back(cut_offs_Hz[c]);
    residual_cut.y.push_back(residual_694(0, 0));
    out.report("vertical_point_694Hz_cut_" + harness::format_number(cut_offs_Hz[c], 5) + "Hz_real_m_per_N", H694(0, 0).real(), "m/N");
  }
  out.add_table(std::move(truncation));
  out.add_figure({"truncation_694Hz", "Point receptance at 694 Hz against the wheelset cut-off (a point load: the sum keeps growing)",
                  "wheelset.max_frequency_Hz (Hz)", "m/N", harness::Figure::Axes::linear, {vertical_694, lateral_694, residual_cut}, {}});
  double worst_ratio = 0.0;
  for (std::size_t c = 1; c < difference_by_cut.size(); ++c)
    worst_ratio = std::max(worst_ratio, difference_by_cut[c] / difference_by_cut[c - 1]);
  out.measure("vertical_point_difference_worst_ratio_to_lower_cut", worst_ratio);
}

// The modal sum on a fine grid beside the direct points, and the differences beside the residuals.
void add_direct_figures(harness::Outcome& out, const DirectComparison& d, const TestFrequencyRows& rows, double f_cut_Hz) {
  std::array<harness::Series, 2> modal_curve;
  for (int k = 0; k < 2; ++k) {
    modal_curve[k] = {std::string(geometry::name(kAxes[k])) + " point, modal sum", {}, {}, harness::Series::Style::lines};
  }
  for (double f : track::log_frequencies(20.0, 0.5 * f_cut_Hz, 300)) {
    const Eigen::MatrixXcd Hm = d.modal.at(f, d.t.probe, d.t.load);
    for (int k = 0; k < 2; ++k) {
      modal_curve[k].x.push_back(f);
      modal_curve[k].y.push_back(std::abs(Hm(k, k)));
    }
  }
  out.add_figure({"direct_vs_modal", "Point receptance at the outer tread at rest: modal sum against the direct FE solve",
                  "f (Hz)", "|H| (m/N)", harness::Figure::Axes::log_log,
                  {modal_curve[0], rows.direct_curve[0], modal_curve[1], rows.direct_curve[1]}, {}});
  out.add_figure({"difference_vs_residual", "Direct minus modal (real part) against the static residual of the modes above the cut-off",
                  "f (Hz)", "m/N", harness::Figure::Axes::log_x, {rows.difference[0], rows.residual[0], rows.difference[1], rows.residual[1]}, {}});
}

std::string direct_note(const ModalBasis& b, const DirectComparison& d) {
  return "Default wheelset (" + b.mesh.summary() + "), outer tread on the nominal rolling circle (y = " + harness::format_number(d.p.y_m) +
         " m, r = " + harness::format_number(d.p.r_m) + " m, theta = pi). Both sides carry the damping beta K (modally beta omega_i^2, "
         "zeta = 1e-3 at the cut-off). The direct solve sums harmonics 0.." + std::to_string(d.harmonics) +
         " (those the 6 kHz model keeps) and the static residual is the inertia-relief static flexibility of the FE in "
         "the same harmonics minus sum_kept phi phi / omega^2. Bound of each row: every dropped mode has omega_i >= the "
         "cut-off omega_c, so with x = omega^2 / omega_c^2 and eps = omega beta, |term / static term - 1| <= (x + eps) / "
         "(1 - x); for a point receptance all static terms are positive, for the cross term Cauchy-Schwarz bounds their "
         "absolute sum by sqrt(G_pp G_qq).";
}

harness::Outcome receptance_direct(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const WheelsetOptions o = default_options(ctx);
  const std::array<double, 4> cut_offs_Hz = compared_cut_offs_Hz(o);
  const std::vector<WheelsetModel> models = models_by_cut_off(ctx, o, cut_offs_Hz);
  DirectComparison d = direct_comparison(models, o);
  ctx.progress(0.4);
  const TestFrequencyRows rows = compare_at_test_frequencies(ctx, d, o.max_frequency_Hz, out);
  out.report("direct_solves_by_the_complex_factorisation", d.direct.complex_factorisations(), "-");
  compare_cut_offs(out, models, cut_offs_Hz, d, rows.H_first, o);
  ctx.progress(0.95);
  add_direct_figures(out, d, rows, o.max_frequency_Hz);
  out.add_table(rows.table);
  out.report("harmonics_in_the_direct_solve", d.harmonics + 1, "-");
  out.report("stiffness_damping_beta_s", d.beta_s, "s");
  out.note(direct_note(models[kDefaultCutOff].basis(), d));
  return out;
}

// The rigid body's receptance from the polygon's exact mass and inertia (Green), about the centre
// of mass (principal axes X_T, Y_T, Z_T for a body of revolution): -(F/m + (J^-1 (d_q x F)) x d_p) / omega^2.
cd rigid_body_receptance(const geometry::SectionIntegrals& e, const Eigen::Vector3d& load_at, const Eigen::Vector3d& load_dir,
                         const Eigen::Vector3d& probe_at, const Eigen::Vector3d& probe_dir, double f_Hz) {
  const double w = kTwoPi * f_Hz;
  const Eigen::Vector3d c(0.0, e.centre_y_m, 0.0);
  const Eigen::Vector3d J(e.diametral_inertia_kg_m2, e.axial_inertia_kg_m2, e.diametral_inertia_kg_m2);
  const Eigen::Vector3d angular = (load_at - c).cross(load_dir).cwiseQuotient(J);
  const Eigen::Vector3d linear = load_dir / e.mass_kg + angular.cross(probe_at - c);
  return -probe_dir.dot(linear) / (w * w);
}

Eigen::Vector3d spatial(const TreadPoint& p) { return spatial_point(p.y_m, p.r_m, std::numbers::pi); }

// 2. wheelset.model = "rigid": the receptance of the six rigid modes against the rigid body.
harness::Outcome receptance_rigid(const harness::CaseContext& ctx) {
  harness::Outcome out;
  WheelsetOptions o = default_options(ctx);
  o.rigid = true;
  const WheelsetModel ws = WheelsetModel::build(o, ctx.cache_dir);
  const auto exact = ws.section().integrals(o.material.density_kg_per_m3);
  const TreadPoint outer = tread_point(ws, geometry::Side::outer, 0.0), inner = tread_point(ws, geometry::Side::inner, 0.0);
  const TreadProjections to = projections(ws, outer), ti = projections(ws, inner);
  Eigen::MatrixXd probe(4, ws.mode_count());
  probe << to.probe, ti.probe;
  const ModalDynamics rest = ModalDynamics::of(ws, FrameMotion{});
  const ModalReceptance modal(rest.stiffness, rest.damping);
  const std::array<const TreadPoint*, 4> probe_at = {&outer, &outer, &inner, &inner};
  const std::array<geometry::Direction, 4> probe_axis = {kAxes[0], kAxes[1], kAxes[0], kAxes[1]};
  const std::array<std::string, 4> probe_name = {"point_vertical", "point_lateral", "cross_wheel_vertical", "cross_wheel_lateral"};
  harness::Table table{"rigid", "Rigid wheelset: modal receptance against the rigid-body closed form (force at the outer tread)",
                       {"f (Hz)", "force", "response", "modal (m/N)", "closed form (m/N)", "relative error"}, {}};
  double worst = 0.0;
  for (double f : {10.0, 100.0, kCorrugation_Hz, 2000.0}) {
    const Eigen::MatrixXcd H = modal.at(f, probe, to.load);
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 4; ++i) {
        const cd cf = rigid_body_receptance(exact, spatial(outer), geometry::unit_vector(kAxes[k]), spatial(*probe_at[i]),
                                            geometry::unit_vector(probe_axis[i]), f);
        const double err = std::abs(H(i, k) - cf) / std::abs(cf);
        worst = std::max(worst, err);
        const std::string name = std::string(geometry::name(kAxes[k])) + "_force_" + probe_name[i];
        if (f == kCorrugation_Hz) out.measure(name + "_694Hz_m_per_N", H(i, k).real(), cf.real());
        table.rows.push_back({harness::format_number(f, 5), geometry::name(kAxes[k]), probe_name[i], harness::format_number(H(i, k).real(), 10), harness::format_number(cf.real(), 10), harness::format_number(err, 3)});
      }
  }
  out.measure("worst_relative_error", worst);
  out.add_table(std::move(table));
  out.report("mass_kg", exact.mass_kg, "kg");
  out.report("diametral_inertia_kg_m2", exact.diametral_inertia_kg_m2, "kg m2");
  out.report("axial_inertia_kg_m2", exact.axial_inertia_kg_m2, "kg m2");
  out.note("wheelset.model = \"rigid\" on the default mesh (" + ws.basis().mesh.summary() + "), at rest; forces at the outer "
           "tread (y = " + harness::format_number(outer.y_m) + " m, r = " + harness::format_number(outer.r_m) + " m, bottom of the wheel), responses there and at the "
           "inner tread. Closed form from the polygon's exact integrals (mass, centre, axial and diametral inertia).");
  return out;
}

// The local maximum of |H(f)| nearest f0 within +-0.5 %: sampled every 0.025 %, refined by a parabola
// through the best sample and its neighbours; empty when the window's largest sample is at its edge.
std::optional<double> nearest_peak_Hz(const std::function<double(double)>& magnitude, double f0) {
  constexpr int kHalf = 20;
  constexpr double kStep = 2.5e-4;
  std::vector<double> g(2 * kHalf + 1);
  for (int k = -kHalf; k <= kHalf; ++k) g[k + kHalf] = magnitude(f0 * (1.0 + k * kStep));
  const int best = static_cast<int>(std::max_element(g.begin(), g.end()) - g.begin());
  if (best == 0 || best == 2 * kHalf) return std::nullopt;
  const double a = std::log(g[best - 1]), b = std::log(g[best]), c = std::log(g[best + 1]);
  const double shift = 0.5 * (a - c) / (a - 2.0 * b + c);
  return f0 * (1.0 + (best - kHalf + shift) * kStep);
}

// 3. receptance-splitting: at 150 km/h in the paper's curve the n >= 1 peaks split to the
// eigenfrequencies of eq. (26).

constexpr double kSplitTop_Hz = 3000.0;  // the eigenfrequencies and peaks checked lie below

// The default wheelset flexible at rest and at 150 km/h in the paper's curve, and rigid at rest,
// at the outer tread (point receptances along kAxes).
struct SplittingModels {
  WheelsetOptions o;
  WheelsetModel ws, rigid;
  TreadPoint p;
  TreadProjections t, tr;  // the flexible model's, the rigid one's
  ModalDynamics moving;
  ModalReceptance at_speed, at_rest, rigid_at_rest;
};

SplittingModels splitting_models(const harness::CaseContext& ctx) {
  const WheelsetOptions o = default_options(ctx);
  WheelsetOptions o_rigid = o;
  o_rigid.rigid = true;
  WheelsetModel ws = WheelsetModel::build(o, ctx.cache_dir), rigid = WheelsetModel::build(o_rigid, ctx.cache_dir);
  const TreadPoint p = tread_point(ws, geometry::Side::outer, 0.0);
  const TreadProjections t = projections(ws, p), tr = projections(rigid, tread_point(rigid, geometry::Side::outer, 0.0));
  const ModalDynamics moving = ModalDynamics::of(ws, paper_curve_150kmh(o)), rest = ModalDynamics::of(ws, FrameMotion{});
  const ModalDynamics rigid_rest = ModalDynamics::of(rigid, FrameMotion{});
  return {o,
          std::move(ws),
          std::move(rigid),
          p,
          t,
          tr,
          moving,
          ModalReceptance(moving.stiffness, moving.damping),
          ModalReceptance(rest.stiffness, rest.damping),
          ModalReceptance(rigid_rest.stiffness, rigid_rest.damping)};
}

// |H| of the point receptance along kAxes[axis] at f.
double point_magnitude(const ModalReceptance& r, const TreadProjections& t, int axis, double f_Hz) {
  return std::abs(r.at(f_Hz, t.probe.row(axis), t.load.col(axis))(0, 0));
}

// Each n >= 1 eigenfrequency below kSplitTop_Hz against the nearest peak of its family's point
// receptance at speed.
struct SplitPeaks {
  harness::Table table;
  double worst_offset = 0.0;  // relative, over the peaks that are their eigenfrequency's own
  double smallest_split = std::numeric_limits<double>::infinity();  // of an own n >= 2 peak from its rest frequency
  int visible = 0, candidates = 0;
};

SplitPeaks split_peaks(const SplittingModels& s, const std::vector<Eigenfrequency>& eigenfrequencies) {
  const ModalBasis& b = s.ws.basis();
  SplitPeaks r;
  r.table = {"split_peaks", "n >= 1 eigenfrequencies at 150 km/h and the nearest peak of the point receptance",
             {"n", "type", "f at rest (Hz)", "eigenfrequency (Hz)", "receptance", "peak (Hz)", "offset (%)"}, {}};
  // A peak is e's when no eigenfrequency clearly apart from e (beyond the half-power width 2 zeta f)
  // lies nearer to it: otherwise e's own peak has merged into a neighbour's.
  const auto belongs_to = [&](double peak, const Eigenfrequency& e) {
    for (const Eigenfrequency& other : eigenfrequencies)
      if (std::abs(other.f_Hz - e.f_Hz) > 2.0 * s.o.modal_damping * e.f_Hz &&
          std::abs(peak - other.f_Hz) < std::abs(peak - e.f_Hz))
        return false;
    return true;
  };
  for (const Eigenfrequency& e : eigenfrequencies) {
    const HarmonicShape& h = b.shapes[e.shape];
    if (h.rigid || h.n < 1 || e.f_Hz > kSplitTop_Hz) continue;
    ++r.candidates;
    // The receptance where the family moves most: axial shapes laterally, the others vertically.
    const int axis = h.type.find("axial") != std::string::npos || h.type == "axle bending" ? 1 : 0;
    const auto magnitude = [&](double f) { return point_magnitude(s.at_speed, s.t, axis, f); };
    const std::optional<double> peak = nearest_peak_Hz(magnitude, e.f_Hz);
    const bool own = peak && belongs_to(*peak, e);
    const double offset = peak ? std::abs(*peak - e.f_Hz) / e.f_Hz : std::numeric_limits<double>::quiet_NaN();
    if (own) {
      ++r.visible;
      r.worst_offset = std::max(r.worst_offset, offset);
      if (h.n >= 2) r.smallest_split = std::min(r.smallest_split, std::abs(e.f_Hz - h.frequency_Hz) / e.f_Hz);
    }
    const std::string found = !peak ? "no peak within 0.5 %" : own ? harness::format_number(*peak, 6) : harness::format_number(*peak, 6) + " (a neighbour's)";
    r.table.rows.push_back({std::to_string(h.n), h.type, harness::format_number(h.frequency_Hz, 6), harness::format_number(e.f_Hz, 6),
                            axis == 1 ? "lateral" : "vertical", found, own ? harness::format_number(100.0 * offset, 3) : "-"});
  }
  std::sort(r.table.rows.begin(), r.table.rows.end(), [](const auto& a, const auto& c) { return std::stod(a[3]) < std::stod(c[3]); });
  if (r.visible < 4)
    throw std::runtime_error("receptance-splitting: only " + std::to_string(r.visible) +
                             " split peaks stand out in the point receptances: nothing to check against");
  return r;
}

// The converse: every clear peak of the two point receptances at speed (6 dB above the higher
// trough beside it) lies at an eigenfrequency; a receptance that misses the gyroscopic terms keeps
// peaks at the unsplit frequencies, which are no eigenfrequencies at speed.
struct ClearPeaks {
  double worst_offset = 0.0;  // relative, from the nearest eigenfrequency
  int count = 0;
};

ClearPeaks clear_peaks(const SplittingModels& s, const std::vector<Eigenfrequency>& eigenfrequencies) {
  const std::vector<double> scan = track::log_frequencies(50.0, kSplitTop_Hz, 4097);  // steps of 0.1 %
  ClearPeaks r;
  for (int a = 0; a < 2; ++a) {
    std::vector<double> g;
    for (double f : scan) g.push_back(point_magnitude(s.at_speed, s.t, a, f));
    std::vector<std::size_t> maxima;
    for (std::size_t j = 1; j + 1 < g.size(); ++j)
      if (g[j] > g[j - 1] && g[j] >= g[j + 1]) maxima.push_back(j);
    for (std::size_t k = 0; k < maxima.size(); ++k) {
      const std::size_t from = k == 0 ? 0 : maxima[k - 1], to = k + 1 == maxima.size() ? g.size() - 1 : maxima[k + 1];
      const double left = *std::min_element(g.begin() + from, g.begin() + maxima[k]);
      const double right = *std::min_element(g.begin() + maxima[k], g.begin() + to + 1);
      if (g[maxima[k]] < 2.0 * std::max(left, right)) continue;
      ++r.count;
      const std::size_t j = maxima[k];
      const double la = std::log(g[j - 1]), lb = std::log(g[j]), lc = std::log(g[j + 1]);
      const double peak = scan[j] * std::pow(scan[j + 1] / scan[j], 0.5 * (la - lc) / (la - 2.0 * lb + lc));
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigenfrequency& e : eigenfrequencies) nearest = std::min(nearest, std::abs(peak - e.f_Hz) / peak);
      r.worst_offset = std::max(r.worst_offset, nearest);
    }
  }
  return r;
}

// Point receptances flexible at rest / at 150 km/h, rigid, with 694 Hz marked.
void add_point_receptance_figures(harness::Outcome& out, const SplittingModels& s) {
  const std::vector<double> grid = track::log_frequencies(20.0, 4000.0, 700);
  for (int a = 0; a < 2; ++a) {
    harness::Series s_rest{"flexible, at rest", {}, {}, harness::Series::Style::lines};
    harness::Series s_speed{"flexible, 150 km/h in the curve", {}, {}, harness::Series::Style::lines};
    harness::Series s_rigid{"rigid", {}, {}, harness::Series::Style::lines};
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (double f : grid) {
      const double r = point_magnitude(s.at_rest, s.t, a, f);
      const double m = point_magnitude(s.at_speed, s.t, a, f);
      const double g = point_magnitude(s.rigid_at_rest, s.tr, a, f);
      s_rest.x.push_back(f), s_rest.y.push_back(r);
      s_speed.x.push_back(f), s_speed.y.push_back(m);
      s_rigid.x.push_back(f), s_rigid.y.push_back(g);
      lo = std::min({lo, r, m, g});
      hi = std::max({hi, r, m, g});
    }
    harness::Series mark{"694 Hz (corrugation, 150 km/h over 60 mm)", {kCorrugation_Hz, kCorrugation_Hz}, {lo, hi},
                         harness::Series::Style::lines};
    const std::string name = geometry::name(kAxes[a]);
    out.add_figure({name + "_point_receptance", "Default wheelset: " + name + " point receptance at the outer tread",
                    "f (Hz)", "|H| (m/N)", harness::Figure::Axes::log_log, {s_rest, s_speed, s_rigid, mark}, {}});
  }
}

// What makes the point receptance along kAxes[a] at 694 Hz: each mode's part of the total at rest.
void add_contributions_694Hz(harness::Outcome& out, const SplittingModels& s, int a) {
  const ModalBasis& b = s.ws.basis();
  const TreadProjections& t = s.t;
  const Eigen::MatrixXcd x = s.at_rest.modal_response(kCorrugation_Hz, t.load.col(a));
  const cd total = (t.probe.row(a).cast<cd>() * x)(0, 0);
  const cd rigid_total = s.rigid_at_rest.at(kCorrugation_Hz, s.tr.probe.row(a), s.tr.load.col(a))(0, 0);
  const cd speed_total = s.at_speed.at(kCorrugation_Hz, t.probe.row(a), t.load.col(a))(0, 0);
  std::vector<std::pair<double, int>> share;
  for (int i = 0; i < s.ws.mode_count(); ++i) {
    const cd c = t.probe(a, i) * x(i, 0);
    share.push_back({(c * std::conj(total)).real() / std::norm(total), i});
  }
  std::sort(share.begin(), share.end(), [](const auto& l, const auto& r) { return std::abs(l.first) > std::abs(r.first); });
  const std::string name = geometry::name(kAxes[a]);
  harness::Table table{name + "_contributions_694Hz",
                       "Modes that make the " + name + " point receptance at 694 Hz, at rest (total " + harness::format_number(total.real(), 4) +
                           " m/N real; rigid " + harness::format_number(rigid_total.real(), 4) + " m/N)",
                       {"mode", "f (Hz)", "n", "type", "contribution, real (m/N)", "share of the total (%)"}, {}};
  double elastic_above = 0.0, elastic_below = 0.0;
  for (int i = 0; i < s.ws.mode_count(); ++i) {
    const Mode& m = b.modes[i];
    const double c = (t.probe(a, i) * x(i, 0)).real();
    if (!m.rigid) (m.frequency_Hz > kCorrugation_Hz ? elastic_above : elastic_below) += c;
  }
  for (std::size_t k = 0; k < share.size() && k < 10; ++k) {
    const int i = share[k].second;
    const Mode& m = b.modes[i];
    table.rows.push_back({std::to_string(i + 1), harness::format_number(m.frequency_Hz, 6), std::to_string(m.n), m.type,
                          harness::format_number((t.probe(a, i) * x(i, 0)).real(), 4), harness::format_number(100.0 * share[k].first, 3)});
  }
  out.add_table(std::move(table));
  out.report(name + "_point_694Hz_flexible_rest_real_m_per_N", total.real(), "m/N");
  out.report(name + "_point_694Hz_flexible_150kmh_real_m_per_N", speed_total.real(), "m/N");
  out.report(name + "_point_694Hz_rigid_real_m_per_N", rigid_total.real(), "m/N");
  out.report(name + "_point_694Hz_elastic_modes_below_real_m_per_N", elastic_below, "m/N");
  out.report(name + "_point_694Hz_elastic_modes_above_real_m_per_N", elastic_above, "m/N");
}

// Along a contact normal: the rail pushes the outer wheel up and, on a tilted contact (flange root
// side), towards the track centre: e = (0, -sin gamma, cos gamma) at the tread point.
harness::Table normal_receptance_694Hz(const SplittingModels& s) {
  harness::Table normal{"normal_receptance_694Hz", "Receptance at 694 Hz along a tilted contact normal e = (0, -sin gamma, cos gamma) at the outer tread, at rest (real parts)",
                        {"gamma (rad)", "flexible (m/N)", "rigid (m/N)", "flexible - rigid (m/N)"}, {}};
  const Eigen::MatrixXcd H694 = s.at_rest.at(kCorrugation_Hz, s.t.probe, s.t.load), R694 = s.rigid_at_rest.at(kCorrugation_Hz, s.tr.probe, s.tr.load);
  for (double gamma : {0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9}) {
    const Eigen::Vector2cd e(std::cos(gamma), -std::sin(gamma));  // (vertical, lateral) components
    const double flexible = (e.transpose() * H694 * e)(0, 0).real(), rigid_n = (e.transpose() * R694 * e)(0, 0).real();
    normal.rows.push_back({harness::format_number(gamma, 3), harness::format_number(flexible, 4), harness::format_number(rigid_n, 4), harness::format_number(flexible - rigid_n, 4)});
  }
  return normal;
}

std::string splitting_note(const SplittingModels& s) {
  return "Default wheelset, modes below " + harness::format_number(s.o.max_frequency_Hz) + " Hz (" + s.ws.basis().mesh.summary() + "), modal damping " +
         harness::format_number(s.o.modal_damping) + "; outer tread on the nominal rolling circle at the bottom of the wheel. At speed: 150 km/h "
         "in the paper's curve (R = 1000 m, cant 150 mm), eq. (26) with its gyroscopic and convective terms, the receptance "
         "at the point fixed in space. Reference frequencies: the eigenvalues of the same damped homogeneous equation "
         "(as in verification/wheelset/gyroscopic-splitting), each assigned to its dominant meridian shape; a peak is "
         "the local maximum of |H| within 0.5 %, counted as the eigenvalue's own when no eigenfrequency further than the "
         "half-power width (2 zeta f) from it lies nearer the peak (otherwise its peak has merged into a neighbour's; "
         "listed, not checked). "
         "Contributions: mode i's part probe_i q_i of the total; share = Re(c conj(H)) / |H|^2 (the shares sum to 100 %).";
}

harness::Outcome receptance_splitting(const harness::CaseContext& ctx) {
  harness::Outcome out;
  const SplittingModels s = splitting_models(ctx);
  ctx.progress(0.2);
  const std::vector<Eigenfrequency> eigenfrequencies =
      homogeneous_eigenfrequencies(s.ws.basis(), s.moving.stiffness, s.moving.damping);
  SplitPeaks split = split_peaks(s, eigenfrequencies);
  out.measure("worst_split_peak_offset", split.worst_offset);
  const ClearPeaks clear = clear_peaks(s, eigenfrequencies);
  out.measure("worst_clear_peak_to_eigenfrequency_offset", clear.worst_offset);
  out.report("clear_peaks_below_3kHz", clear.count, "-");
  out.report("split_eigenfrequencies_below_3kHz", split.candidates, "-");
  out.report("split_peaks_visible", split.visible, "-");
  // How far an unsplit (at-rest) peak would sit from the checked n >= 2 eigenfrequencies.
  out.report("smallest_checked_n2plus_shift_from_rest", split.smallest_split, "-");
  out.add_table(std::move(split.table));
  ctx.progress(0.6);
  add_point_receptance_figures(out, s);
  ctx.progress(0.9);
  for (int a = 0; a < 2; ++a) add_contributions_694Hz(out, s, a);
  out.add_table(normal_receptance_694Hz(s));
  out.note(splitting_note(s));
  return out;
}

}  // namespace

harness::CaseTable wheelset_receptance_cases() {
  return {
      {"verification/wheelset/receptance-direct", "Wheelset point receptances: modal sum against a direct harmonic FE solve; the difference is the dropped modes' static residual", false, receptance_direct},
      {"verification/wheelset/receptance-rigid", "Rigid wheelset receptances at the treads against the rigid-body closed form", true, receptance_rigid},
      {"verification/wheelset/receptance-splitting", "At 150 km/h the n >= 1 receptance peaks sit at the split eigenfrequencies; receptance figures at 694 Hz", false, receptance_splitting},
  };
}

}  // namespace railvv::verification
