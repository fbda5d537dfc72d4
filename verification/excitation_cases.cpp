#include "verification/excitation_cases.hpp"

#include <bit>
#include <cmath>
#include <sstream>

#include "model/deck/scenario_deck.hpp"
#include "model/excitation/random_roughness.hpp"
#include "model/signal/third_octave.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::verification {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

harness::Outcome third_octave_of_sines(const harness::CaseContext&) {
  // A sine of amplitude A whose frequency is a band's exact centre must read 20 log10(A/√2) in
  // that band and leave the neighbours near empty, for every band of the paper's 20 Hz - 5 kHz.
  const double fs = 20480.0, amplitude = 1.7;
  const std::size_t n = 1 << 16;
  const auto bands = signal::third_octave_bands(20.0, 5000.0);
  double worst_in_band = 0.0, worst_leak = -INFINITY;
  harness::Table table{"bands", "Band level of a sine at each band centre", {"centre_Hz", "level_dB", "closed_form_dB"}, {}};
  const double closed_form = signal::level_dB(amplitude * amplitude / 2.0, 1.0);
  std::vector<double> x(n);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    for (std::size_t i = 0; i < n; ++i) x[i] = amplitude * std::cos(2 * M_PI * bands[b].centre * i / fs);
    const auto ms = signal::band_mean_square(x, fs, bands);
    const double level = signal::level_dB(ms[b], 1.0);
    worst_in_band = std::max(worst_in_band, std::abs(level - closed_form));
    for (std::size_t o = 0; o < bands.size(); ++o) {
      if (o != b && ms[o] > 0) worst_leak = std::max(worst_leak, signal::level_dB(ms[o], 1.0) - level);
    }
    table.rows.push_back({fixed(bands[b].nominal(), 1), fixed(level, 4), fixed(closed_form, 4)});
  }
  harness::Outcome out;
  out.measure("worst_band_level_error_dB", worst_in_band);
  out.report("worst_leakage_to_other_bands_dB", worst_leak, "dB");
  out.add_table(std::move(table));
  return out;
}

harness::Outcome iso3095_realisations(const harness::CaseContext& ctx) {
  const auto iso = excitation::read_band_spectrum(ctx.reference("excitation/iso3095_rail_roughness_limit.csv"));
  const double step = 0.5e-3;                  // resolves the 3.15 mm band with margin
  const std::size_t n = ctx.quick ? 1 << 17 : 1 << 19;  // 65 m or 262 m of rail
  const auto bands = signal::third_octave_bands(1.0 / 0.45, 1.0 / 0.0028);
  double worst = 0.0;
  harness::Figure fig;
  fig.name = "iso3095_realisation";
  fig.title = "Third-octave spectrum of random roughness realisations (eq. 42) against ISO 3095";
  fig.x_label = "wavelength band [cm]";
  fig.y_label = "roughness level [dB re 1 um]";
  fig.axes = harness::Figure::Axes::log_x;
  harness::Series limit{"ISO 3095:2013 limit", {}, {}, harness::Series::Style::linespoints};
  for (std::size_t i = 0; i < iso.wavelength_m.size(); ++i) {
    limit.x.push_back(100.0 * iso.wavelength_m[i]);
    limit.y.push_back(iso.level_dB_re_1um(i));
  }
  fig.series.push_back(limit);
  const int seeds = 5;
  for (int seed = 1; seed <= seeds; ++seed) {
    excitation::RandomRoughnessOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    for (std::uint64_t rail : {0u, 1u}) {
      const auto profile = excitation::random_roughness(iso, o, rail);
      std::vector<double> z(n);
      for (std::size_t i = 0; i < n; ++i) z[i] = profile.height_m(i * step);
      const auto ms = signal::band_mean_square(z, 1.0 / step, bands);
      harness::Series s{"seed " + std::to_string(seed) + (rail ? " inner" : " outer"), {}, {}, harness::Series::Style::points};
      for (std::size_t i = 0; i < iso.wavelength_m.size(); ++i) {
        const auto b = signal::band_containing(1.0 / iso.wavelength_m[i]);
        const double level = signal::level_dB(ms[b.index - bands.front().index], 1e-6);
        worst = std::max(worst, std::abs(level - iso.level_dB_re_1um(i)));
        s.x.push_back(100.0 * iso.wavelength_m[i]);
        s.y.push_back(level);
      }
      if (seed == 1) fig.series.push_back(std::move(s));
    }
    ctx.progress(static_cast<double>(seed) / seeds);
  }
  harness::Outcome out;
  out.measure("worst_band_level_deviation_dB", worst);
  out.report("realisations", 2.0 * seeds, "rails x seeds");
  out.report("record_length_m", n * step, "m");
  out.add_figure(std::move(fig));
  return out;
}

// A coupled run small enough for CI: rigid wheelset, 20 bays, rail modes to 2 kHz, tangent track,
// 30 ms, random roughness on both rails and (the ISO 3095 table standing in for a wheel spectrum)
// on the wheel, so that all three random streams reach the forces.
struct SmallRun {
  simulation::CoupledModel model;
  simulation::Signals signals;
};

SmallRun small_random_run(const harness::CaseContext& ctx, std::uint64_t seed) {
  const std::string text = "[run]\nspeed_kmh = 150.0\nduration_s = 0.03\n[wheelset]\nmodel = \"rigid\"\n"
                           "[track]\nsleepers = 20\nmax_frequency_Hz = 2000.0\n"
                           "[excitation]\nkind = \"random\"\nspectrum = \"ISO3095\"\nwheel_spectrum = \"ISO3095\"\nseed = " +
                           std::to_string(seed) + "\n";
  const simulation::Scenario s = deck::read_scenario(ctx.parse_deck(text, "determinism.toml"));
  simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  simulation::Signals signals = simulation::simulate(model, ss.state).signals;
  return {std::move(model), std::move(signals)};
}

// Samples (over every channel and the time base) whose bit patterns differ; a channel missing
// from either run counts all its samples.
double differing_samples(const simulation::Signals& a, const simulation::Signals& b) {
  auto differ = [](const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) return static_cast<double>(std::max(x.size(), y.size()));
    double n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) n += std::bit_cast<std::uint64_t>(x[i]) != std::bit_cast<std::uint64_t>(y[i]);
    return n;
  };
  double n = differ(a.time_s(), b.time_s());
  for (const auto& name : a.names()) n += b.has(name) ? differ(a[name], b[name]) : a[name].size();
  for (const auto& name : b.names()) n += a.has(name) ? 0.0 : b[name].size();
  return n;
}

// The three irregularities a model's excitation holds, as functions of the rolled distance.
std::vector<std::pair<std::string, std::function<double(double)>>> irregularities(const excitation::Excitation& e) {
  return {{"outer rail", [&e](double x) { return e.rail_height_m(excitation::Rail::outer, x); }},
          {"inner rail", [&e](double x) { return e.rail_height_m(excitation::Rail::inner, x); }},
          {"wheel", [&e](double x) { return e.wheel_radial_deviation_m(x); }}};
}

harness::Outcome determinism(const harness::CaseContext& ctx) {
  const std::uint64_t seed = 7, other_seed = 8;
  const SmallRun a = small_random_run(ctx, seed);
  ctx.progress(0.3);
  const SmallRun b = small_random_run(ctx, seed);
  ctx.progress(0.6);
  const SmallRun c = small_random_run(ctx, other_seed);
  ctx.progress(0.9);
  harness::Outcome out;
  out.measure("same_seed_differing_samples", differing_samples(a.signals, b.signals));
  out.report("compared_samples", static_cast<double>(a.signals.samples() * (a.signals.names().size() + 1)), "-");

  // Other seed: other realisations (no sample of any irregularity equal along 10 m), with the
  // band levels of the spectrum, each realisation against the table and the two against each other.
  const auto iso = excitation::read_band_spectrum(ctx.reference("excitation/iso3095_rail_roughness_limit.csv"));
  const double step = 0.5e-3;
  const std::size_t n = 1 << 17;  // 65 m: the 40 cm band ~ 160 bins wide
  const auto bands = signal::third_octave_bands(1.0 / 0.45, 1.0 / 0.0028);
  auto levels = [&](const std::function<double(double)>& z) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = z(i * step);
    const auto ms = signal::band_mean_square(v, 1.0 / step, bands);
    std::vector<double> l;
    for (double w : iso.wavelength_m) l.push_back(signal::level_dB(ms[signal::band_containing(1.0 / w).index - bands.front().index], 1e-6));
    return l;
  };
  const auto ia = irregularities(a.model.excitation()), ic = irregularities(c.model.excitation());
  double equal = 0.0, worst_vs_table = 0.0, worst_between = 0.0;
  for (std::size_t k = 0; k < ia.size(); ++k) {
    for (std::size_t i = 0; i < 20000; ++i) equal += ia[k].second(i * step) == ic[k].second(i * step);
    const auto la = levels(ia[k].second), lc = levels(ic[k].second);
    for (std::size_t j = 0; j < iso.wavelength_m.size(); ++j) {
      worst_vs_table = std::max({worst_vs_table, std::abs(la[j] - iso.level_dB_re_1um(j)), std::abs(lc[j] - iso.level_dB_re_1um(j))});
      worst_between = std::max(worst_between, std::abs(la[j] - lc[j]));
    }
  }
  out.measure("other_seed_equal_profile_samples", equal);
  out.measure("worst_band_level_deviation_dB", worst_vs_table);
  out.measure("worst_band_level_difference_between_seeds_dB", worst_between);
  double force_difference = 0.0;
  for (const char* channel : {"outer_vertical_N", "inner_vertical_N"}) {
    for (std::size_t i = 0; i < std::min(a.signals.samples(), c.signals.samples()); ++i) {
      force_difference = std::max(force_difference, std::abs(a.signals[channel][i] - c.signals[channel][i]));
    }
  }
  out.report("other_seed_max_vertical_force_difference_N", force_difference, "N");
  out.report("output_samples", static_cast<double>(a.signals.samples()), "-");
  out.note("Scenario: rigid wheelset, tangent track of 20 bays, rail modes to 2 kHz, 150 km/h, 30 ms; ISO 3095 random roughness on "
           "both rails and on the wheel; seeds " + std::to_string(seed) + " (twice) and " + std::to_string(other_seed) + ".");
  return out;
}

}  // namespace

void add_excitation_cases(harness::CaseRegistry& registry) {
  registry.add({"verification/signal/third-octave-sines",
                "Third-octave analysis (IEC 61260 base 10) of sines at every band centre, 20 Hz - 5 kHz",
                harness::CaseKind::verification, true, third_octave_of_sines});
  registry.add({"verification/excitation/iso3095-realisation",
                "Random roughness (eq. 42) reproduces the ISO 3095 band levels for 5 seeds on both rails",
                harness::CaseKind::verification, true, iso3095_realisations});
  registry.add({"verification/excitation/determinism",
                "Random roughness runs: the same seed gives bitwise the same signals; another seed another realisation "
                "with the same band levels",
                harness::CaseKind::verification, true, determinism});
}

}  // namespace railvv::verification
