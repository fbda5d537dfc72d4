// Validation of the coupled simulation under rail corrugation against the paper's Section 5.1
// (docs/modelling.md#corrugation-and-roughness): the harmonics of the contact force and the
// rigid/flexible difference. Long runs.
#include "bench/case.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>

#include "model/deck/scenario_deck.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "validation/bands.hpp"

namespace railvv::validation {

namespace {

// The frequency of the largest spectral peak of x within [lo, hi] Hz: Hann window, 8x zero
// padding and a parabola through the three highest bins of the log magnitude, so that the peak
// of a stationary harmonic is located to a small fraction of the record's 1/T resolution.
double peak_frequency_Hz(const std::vector<double>& x, double fs, double lo, double hi) {
  const std::size_t n = x.size(), m = 8 * n;
  double mean = 0.0;
  for (double v : x) mean += v / n;
  std::vector<double> padded(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) padded[i] = (x[i] - mean) * (0.5 - 0.5 * std::cos(2.0 * M_PI * (i + 0.5) / n));
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  const std::size_t k0 = static_cast<std::size_t>(std::ceil(lo * m / fs)), k1 = static_cast<std::size_t>(hi * m / fs);
  std::size_t best = k0;
  for (std::size_t k = k0; k <= k1; ++k) {
    if (std::abs(spectrum[k]) > std::abs(spectrum[best])) best = k;
  }
  const double a = std::log(std::abs(spectrum[best - 1])), b = std::log(std::abs(spectrum[best])),
               c = std::log(std::abs(spectrum[best + 1]));
  const double shift = 0.5 * (a - c) / (a - 2.0 * b + c);
  return (best + shift) * fs / m;
}

// The amplitude of the harmonic at f of x: the single-frequency DFT of the Hann-windowed record,
// its mean removed, 2 |sum w x exp(-i 2 pi f t)| / sum w. At a known frequency (V / lambda) this
// reads the corrugation-synchronous component alone; the sleeper passing's lines, a decade below,
// leak through the window's sidelobes far below a per cent.
double harmonic_amplitude(const std::vector<double>& x, double fs, double f_Hz) {
  const std::size_t n = x.size();
  double mean = 0.0;
  for (double v : x) mean += v / n;
  std::complex<double> sum = 0.0;
  double weights = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * M_PI * (i + 0.5) / n);
    sum += w * (x[i] - mean) * std::polar(1.0, -2.0 * M_PI * f_Hz * i / fs);
    weights += w;
  }
  return 2.0 * std::abs(sum) / weights;
}

struct CorrugationRun {
  simulation::Signals signals;
  double steady_outer_N = 0.0, steady_inner_N = 0.0;
};

CorrugationRun run(const simulation::Scenario& s, const harness::CaseContext& ctx) {
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  CorrugationRun r;
  r.signals = simulation::simulate(model, ss.state).signals;
  r.steady_outer_N = ss.evaluation.wheels[0].forces.vertical_N;
  r.steady_inner_N = ss.evaluation.wheels[1].forces.vertical_N;
  return r;
}

// Samples of a channel after the first `skip_s` (the start from the steady state).
std::vector<double> after(const simulation::Signals& s, const std::string& channel, double skip_s) {
  std::vector<double> v;
  for (std::size_t i = 0; i < s.samples(); ++i) {
    if (s.time_s()[i] >= skip_s) v.push_back(s[channel][i]);
  }
  return v;
}

double peak_to_peak(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// The start from the steady state of the even track is left out of every measure: 50 ms, over
// three periods of the P2 resonance.
constexpr double kSkip_s = 0.05;

// Section 5.1's rigid over flexible peak-to-peak of the whole vertical force, per wheel.
uncertainty::Quantities corrugation_claims(const CorrugationRun& flexible, const CorrugationRun& rigid) {
  uncertainty::Quantities q;
  for (const char* wheel : {"outer", "inner"}) {
    const std::string channel = std::string(wheel) + "_vertical_N";
    q[std::string(wheel) + "_rigid_over_flexible_p2p"] =
        peak_to_peak(after(rigid.signals, channel, kSkip_s)) / peak_to_peak(after(flexible.signals, channel, kSkip_s));
  }
  return q;
}

uncertainty::Quantities corrugation_point(const harness::CaseContext& ctx) {
  simulation::Scenario s = deck::read_scenario(ctx.load_deck("validation/cases/curve-corrugation.toml"));
  const CorrugationRun flexible = run(s, ctx);
  s.wheelset.rigid = true;
  return corrugation_claims(flexible, run(s, ctx));
}

harness::Outcome harmonic_corrugation(const harness::CaseContext& ctx) {
  simulation::Scenario s = deck::read_scenario(ctx.load_deck("validation/cases/curve-corrugation.toml"));
  const CorrugationRun flexible = run(s, ctx);
  ctx.progress(0.5);
  s.wheelset.rigid = true;
  const CorrugationRun rigid = run(s, ctx);
  ctx.progress(1.0);
  const double skip = kSkip_s;
  const double fs = flexible.signals.sample_rate_Hz();
  const double V = s.run.speed_m_s;
  const double f_corrugation = V / s.excitation.wavelength_m, f_sleeper = V / s.track.sleeper_spacing_m;
  harness::Outcome out;
  for (const char* wheel : {"outer", "inner"}) {
    const std::string w(wheel);
    const auto fv = after(flexible.signals, w + "_vertical_N", skip);
    const auto fl = after(flexible.signals, w + "_lateral_N", skip);
    out.measure(w + "_vertical_corrugation_Hz", peak_frequency_Hz(fv, fs, 0.8 * f_corrugation, 1.2 * f_corrugation), f_corrugation);
    out.measure(w + "_vertical_sleeper_passing_Hz", peak_frequency_Hz(fv, fs, 0.8 * f_sleeper, 1.2 * f_sleeper), f_sleeper);
    out.measure(w + "_lateral_corrugation_Hz", peak_frequency_Hz(fl, fs, 0.8 * f_corrugation, 1.2 * f_corrugation), f_corrugation);
    out.measure(w + "_lateral_sleeper_passing_Hz", peak_frequency_Hz(fl, fs, 0.8 * f_sleeper, 1.2 * f_sleeper), f_sleeper);
    const auto rv = after(rigid.signals, w + "_vertical_N", skip);
    const double p2p_flexible = peak_to_peak(fv);
    const double p2p_rigid = peak_to_peak(rv);
    out.report(w + "_flexible_p2p_N", p2p_flexible, "N");
    out.report(w + "_rigid_p2p_N", p2p_rigid, "N");
    // The other reading of Section 5.1: the peak-to-peak of the corrugation-synchronous component alone.
    const double h_flexible = harmonic_amplitude(fv, fs, f_corrugation), h_rigid = harmonic_amplitude(rv, fs, f_corrugation);
    out.report(w + "_flexible_corrugation_harmonic_p2p_N", 2.0 * h_flexible, "N");
    out.report(w + "_rigid_corrugation_harmonic_p2p_N", 2.0 * h_rigid, "N");
    out.report(w + "_rigid_over_flexible_corrugation_harmonic", h_rigid / h_flexible, "-");
  }
  for (const auto& [q, v] : corrugation_claims(flexible, rigid)) out.measure(q, v);
  out.report("outer_steady_vertical_N", flexible.steady_outer_N, "N");
  out.report("inner_steady_vertical_N", flexible.steady_inner_N, "N");
  harness::Figure fig;
  fig.name = "vertical_force";
  fig.title = "Vertical contact forces on the corrugated curve, 150 km/h (cf. Fig. 3)";
  fig.x_label = "t [s]";
  fig.y_label = "vertical contact force on the rail [kN]";
  for (const auto* r : {&flexible, &rigid}) {
    for (const char* wheel : {"outer", "inner"}) {
      harness::Series series{std::string(r == &flexible ? "flexible, " : "rigid, ") + wheel, {}, {}, harness::Series::Style::lines};
      for (std::size_t i = 0; i < r->signals.samples(); ++i) {
        const double t = r->signals.time_s()[i];
        if (t < skip || t > skip + 0.05) continue;
        series.x.push_back(t);
        series.y.push_back(1e-3 * r->signals[std::string(wheel) + "_vertical_N"][i]);
      }
      fig.series.push_back(std::move(series));
    }
  }
  out.add_figure(std::move(fig));
  out.note("Two readings of Section 5.1's peak-to-peak: the whole vertical force (checked; in this model its swing is the "
           "sleeper passing's, about +-8 kN in the curve) and the component at V / lambda alone (reported: the Hann-windowed "
           "harmonic's peak-to-peak, *_corrugation_harmonic_*); the rationale of the check table argues which the paper's "
           "words support.");
  // 0.15 s per run in the band study: 0.1 s after the start, seven periods of the sleeper passing
  // (the whole force is periodic in the bay, 14.4 ms, since V / lambda is ten times V / d).
  validation::add_bands(out, ctx,
                        {"validation/excitation/harmonic-corrugation", {"outer_rigid_over_flexible_p2p", "inner_rigid_over_flexible_p2p"},
                         32, {{"run.duration_s", 0.15, "band study: 0.1 s after the start"}}},
                        corrugation_point);
  return out;
}

}  // namespace

harness::CaseTable excitation_cases() {
  return {
      {"validation/excitation/harmonic-corrugation",
       "60 mm, 2.42 um corrugation in the curve at 150 km/h: force harmonics and rigid/flexible peak-to-peak (Figs 3-4)",
       false, harmonic_corrugation,
       {"validation/cases/curve-corrugation.toml"}},
  };
}

}  // namespace railvv::validation
