// Validation of the coupled simulation under random rail roughness against the paper's Section 5.2
// (Figs. 5-9; docs/modelling.md#corrugation-and-roughness): the extreme vertical forces relative to
// the steady state, over several seeds, and the third-octave band spectra of the vertical force for
// the flexible and the rigid wheelset. Its deck is validation/cases/curve-random-roughness.toml. A
// long run: not quick.
#include "bench/case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "bench/number_format.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/signal/third_octave.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"
#include "validation/bands.hpp"

namespace railvv::validation {

namespace {

using geometry::Side;

// Seeds 1..kSeeds, each giving both rails their own realisation of eq. (42). Five seeds is the
// fewest whose spread of extremes says whether the paper's ratios are met rather than one draw's
// luck; each seed costs one flexible and one rigid run.
constexpr int kSeeds = 5;
// The run starts from the steady state of the even track, so the roughness under the wheels
// switches on at t = 0; 30 ms (two periods of the ~70 Hz P2 resonance, at its damping a decay to
// a few per cent) are left out of every measure.
constexpr double kSettle_s = 0.03;
// Bands of the force spectra: up to half the 10 kHz Nyquist of the 20 kHz output, as the
// paper's model is valid to 1.5 kHz and its Figs. 8-9 end at a few kHz.
constexpr double kLowestBand_Hz = 31.5, kHighestBand_Hz = 5000.0;

struct RoughnessRun {
  simulation::Signals signals;
  std::array<double, 2> steady_vertical_N{};           // by geometry::index(Side)
  std::array<std::vector<double>, 2> roughness_m;      // the rail's height under each wheel, per sample
  double real_time_factor = 0.0;
};

// The samples of `v` at t >= kSettle_s.
std::vector<double> settled(const simulation::Signals& s, const std::vector<double>& v) {
  std::vector<double> out;
  for (std::size_t i = 0; i < s.samples(); ++i) {
    if (s.time_s()[i] >= kSettle_s) out.push_back(v[i]);
  }
  return out;
}

// One run per seed, all from the steady state of the even track (it ignores the irregularity,
// so every seed shares it; later seeds warm-start from the first).
std::vector<RoughnessRun> run_seeds(simulation::Scenario s, bool rigid, const harness::CaseContext& ctx, int runs_before,
                                    int runs_total) {
  s.wheelset.rigid = rigid;
  std::vector<RoughnessRun> runs;
  std::optional<simulation::SteadyState> first;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    s.excitation.random.seed = static_cast<std::uint64_t>(seed);
    const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
    simulation::SteadyStateOptions so;
    if (first) so.warm_start = &*first;
    const simulation::SteadyState ss = simulation::solve_steady_state(model, so);
    if (!first) first = ss;
    const int done = runs_before + seed - 1;
    const simulation::SimulationResult r = simulation::simulate(
        model, ss.state, {}, [&](double f) { ctx.progress((done + f) / runs_total); });
    RoughnessRun run;
    run.signals = r.signals;
    run.real_time_factor = r.real_time_factor();
    for (Side w : geometry::kSides) {
      const int k = geometry::index(w);
      run.steady_vertical_N[k] = ss.evaluation.wheels[k].forces.vertical_N;
      for (double t : r.signals.time_s()) {
        run.roughness_m[k].push_back(model.excitation().rail_height_m(w, model.rail_position_m(w, t)));
      }
    }
    runs.push_back(std::move(run));
    ctx.progress(static_cast<double>(done + 1) / runs_total);
  }
  return runs;
}

std::string vertical(Side w) { return std::string(geometry::name(w)) + "_vertical_N"; }

// Extreme vertical force over the steady one: the maximum on the outer wheel, the minimum on
// the inner (Section 5.2's "maximum dynamic force on the outer wheel", "minimum contact force
// on the inner wheel").
double extreme_over_steady(const RoughnessRun& run, Side w) {
  const auto f = settled(run.signals, run.signals[vertical(w)]);
  const double extreme = w == Side::outer ? *std::max_element(f.begin(), f.end()) : *std::min_element(f.begin(), f.end());
  return extreme / run.steady_vertical_N[geometry::index(w)];
}

struct Spread {
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
};

Spread spread_of(const std::vector<double>& v) {
  Spread s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(s.std / (v.size() - 1)) : 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

// Third-octave levels of a channel, its band mean squares averaged over the seeds (the energy
// mean, the estimate of the band level of the random process), in dB re `reference`.
std::vector<double> mean_band_levels(const std::vector<RoughnessRun>& runs,
                                     const std::function<const std::vector<double>&(const RoughnessRun&)>& channel,
                                     const std::vector<signal::ThirdOctaveBand>& bands, double reference) {
  std::vector<double> ms(bands.size(), 0.0);
  for (const RoughnessRun& run : runs) {
    const double fs = run.signals.sample_rate_Hz();
    const auto m = signal::band_mean_square(settled(run.signals, channel(run)), fs, bands);
    for (std::size_t b = 0; b < bands.size(); ++b) ms[b] += m[b] / runs.size();
  }
  std::vector<double> levels;
  for (double m : ms) levels.push_back(signal::level_dB(m, reference));
  return levels;
}

// Mean absolute level difference over the bands below (`above` false) or from 1 kHz up.
double mean_abs_difference_dB(const std::vector<double>& a, const std::vector<double>& b,
                              const std::vector<signal::ThirdOctaveBand>& bands, bool above) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < bands.size(); ++k) {
    if ((bands[k].nominal() >= 1000.0) != above) continue;
    sum += std::abs(a[k] - b[k]);
    ++n;
  }
  return sum / n;
}

harness::Series history(const RoughnessRun& run, const std::vector<double>& v, const std::string& label, double scale,
                        double offset) {
  harness::Series s{label, {}, {}, harness::Series::Style::lines};
  for (std::size_t i = 0; i < run.signals.samples(); ++i) {
    if (run.signals.time_s()[i] < kSettle_s) continue;
    s.x.push_back(run.signals.time_s()[i]);
    s.y.push_back(scale * v[i] + offset);
  }
  return s;
}

// Figs. 5-7: the force histories of seed 1, flexible and rigid; the vertical one with the
// roughness under each wheel overlaid (scaled and offset, as the paper does in Fig. 3).
harness::Figure force_histories(const RoughnessRun& flexible, const RoughnessRun& rigid, const std::string& component,
                                const std::string& title, bool with_roughness) {
  harness::Figure fig;
  fig.name = component + "_force";
  fig.title = title;
  fig.x_label = "t [s]";
  fig.y_label = component + " contact force on the rail [kN]";
  double lowest_kN = INFINITY;
  for (const auto* run : {&flexible, &rigid}) {
    for (Side w : geometry::kSides) {
      const std::string channel = std::string(geometry::name(w)) + "_" + component + "_N";
      const std::string label = std::string(run == &flexible ? "flexible, " : "rigid, ") + std::string(geometry::name(w));
      fig.series.push_back(history(*run, run->signals[channel], label, 1e-3, 0.0));
      const auto& y = fig.series.back().y;
      lowest_kN = std::min(lowest_kN, *std::min_element(y.begin(), y.end()));
    }
  }
  if (with_roughness) {
    // Half a kN per um, the two rails stacked below the forces.
    const double kN_per_m = 0.5e6;
    double peak_kN = 0.0;
    for (const auto& z : flexible.roughness_m) {
      for (double v : z) peak_kN = std::max(peak_kN, kN_per_m * std::abs(v));
    }
    double offset_kN = std::floor(lowest_kN - peak_kN - 2.0);
    for (Side w : geometry::kSides) {
      const std::string label = std::string(geometry::name(w)) + " rail roughness, 1 um = 0.5 kN, offset " + harness::format_fixed(offset_kN, 0) + " kN";
      fig.series.push_back(history(flexible, flexible.roughness_m[geometry::index(w)], label, kN_per_m, offset_kN));
      offset_kN = std::floor(offset_kN - 2.0 * peak_kN - 2.0);
    }
  }
  return fig;
}

// Figs. 8-9: band levels of the vertical force (dB re 1 kN) of both models and of the roughness
// under the wheel (dB re 1 um), all against frequency.
harness::Figure band_spectrum_figure(Side w, const std::vector<signal::ThirdOctaveBand>& bands, const std::vector<double>& flexible,
                                     const std::vector<double>& flexible_added, const std::vector<double>& rigid,
                                     const std::vector<double>& roughness) {
  const std::string wheel(geometry::name(w));
  harness::Figure fig;
  fig.name = wheel + "_band_spectrum";
  fig.title = "Third-octave spectrum of the " + wheel + " vertical force, mean of " + std::to_string(kSeeds) +
              " seeds (cf. Fig. " + (w == Side::inner ? "8" : "9") + ")";
  fig.x_label = "third-octave band [Hz]";
  fig.y_label = "force [dB re 1 kN], roughness [dB re 1 um]";
  fig.axes = harness::Figure::Axes::log_x;
  const std::array<std::pair<std::string, const std::vector<double>*>, 4> curves{
      {{"flexible wheelset", &flexible},
       {"flexible, rough run minus smooth run", &flexible_added},
       {"rigid wheelset", &rigid},
       {wheel + " rail roughness", &roughness}}};
  for (const auto& [label, levels] : curves) {
    harness::Series s{label, {}, {}, harness::Series::Style::linespoints};
    for (std::size_t b = 0; b < bands.size(); ++b) {
      if (!std::isfinite((*levels)[b])) continue;
      s.x.push_back(bands[b].nominal());
      s.y.push_back((*levels)[b]);
    }
    fig.series.push_back(std::move(s));
  }
  return fig;
}

const std::vector<double>& vertical_of(const RoughnessRun& r, Side w) { return r.signals[vertical(w)]; }

double peak_band_Hz(const std::vector<double>& levels, const std::vector<signal::ThirdOctaveBand>& bands) {
  return bands[std::max_element(levels.begin(), levels.end()) - levels.begin()].nominal();
}

// The checked quantities of Section 5.2 from the seeds' runs of both wheelsets.
uncertainty::Quantities roughness_claims(const std::vector<RoughnessRun>& flexible, const std::vector<RoughnessRun>& rigid) {
  const auto bands = signal::third_octave_bands(kLowestBand_Hz, kHighestBand_Hz);
  uncertainty::Quantities q;
  for (Side w : geometry::kSides) {
    std::vector<double> ratios;
    for (const RoughnessRun& run : flexible) ratios.push_back(extreme_over_steady(run, w));
    q[w == Side::outer ? "outer_max_over_steady" : "inner_min_over_steady"] = spread_of(ratios).mean;
    const auto force = [w](const RoughnessRun& r) -> const std::vector<double>& { return vertical_of(r, w); };
    const auto lf = mean_band_levels(flexible, force, bands, 1e3);
    const auto lr = mean_band_levels(rigid, force, bands, 1e3);
    const std::string wheel(geometry::name(w));
    q[wheel + "_peak_band_Hz"] = peak_band_Hz(lf, bands);
    q[wheel + "_models_differ_mainly_above_1kHz"] =
        mean_abs_difference_dB(lf, lr, bands, false) < mean_abs_difference_dB(lf, lr, bands, true) ? 1.0 : 0.0;
  }
  return q;
}

// One run of the even rail (no roughness) from the same steady state: its force is the
// deterministic response to the discrete supports (sleeper passing) that every seed shares.
RoughnessRun smooth_run(simulation::Scenario s, bool rigid, const harness::CaseContext& ctx) {
  s.wheelset.rigid = rigid;
  s.excitation.kind = excitation::ExcitationKind::none;
  const simulation::CoupledModel model = simulation::CoupledModel::build(s, ctx.cache_dir);
  const simulation::SteadyState ss = simulation::solve_steady_state(model);
  RoughnessRun run;
  run.signals = simulation::simulate(model, ss.state).signals;
  return run;
}

// The seeds' runs less the smooth run, sample by sample (the same time steps): the force that
// the roughness adds.
std::vector<RoughnessRun> minus(const std::vector<RoughnessRun>& runs, const RoughnessRun& smooth) {
  std::vector<RoughnessRun> out;
  for (const RoughnessRun& r : runs) {
    RoughnessRun d;
    d.steady_vertical_N = r.steady_vertical_N;
    const std::size_t n = std::min(r.signals.samples(), smooth.signals.samples());
    for (std::size_t i = 0; i < n; ++i) {
      d.signals.append_time(r.signals.time_s()[i]);
      for (Side w : geometry::kSides) d.signals.append(vertical(w), r.signals[vertical(w)][i] - smooth.signals[vertical(w)][i]);
    }
    out.push_back(std::move(d));
  }
  return out;
}

harness::Outcome random_roughness(const harness::CaseContext& ctx) {
  const simulation::Scenario s =
      deck::read_scenario(ctx.load_deck("validation/cases/curve-random-roughness.toml"));
  const std::vector<RoughnessRun> flexible = run_seeds(s, false, ctx, 0, 2 * kSeeds);
  const std::vector<RoughnessRun> rigid = run_seeds(s, true, ctx, kSeeds, 2 * kSeeds);
  const auto bands = signal::third_octave_bands(kLowestBand_Hz, kHighestBand_Hz);
  const uncertainty::Quantities claims = roughness_claims(flexible, rigid);
  const std::vector<RoughnessRun> flexible_added = minus(flexible, smooth_run(s, false, ctx));

  harness::Outcome out;
  harness::Table per_seed{"extremes", "Extreme vertical force over the steady force, per seed",
                          {"seed", "flexible outer max", "flexible inner min", "rigid outer max", "rigid inner min"}, {}};
  std::array<std::vector<double>, 2> ratio_flexible, ratio_rigid;
  for (int k = 0; k < kSeeds; ++k) {
    std::vector<std::string> row{std::to_string(k + 1)};
    for (Side w : geometry::kSides) {
      ratio_flexible[geometry::index(w)].push_back(extreme_over_steady(flexible[k], w));
      ratio_rigid[geometry::index(w)].push_back(extreme_over_steady(rigid[k], w));
    }
    for (const auto* r : {&ratio_flexible, &ratio_rigid}) {
      for (Side w : geometry::kSides) row.push_back(harness::format_fixed((*r)[geometry::index(w)].back(), 3));
    }
    per_seed.rows.push_back(std::move(row));
  }
  for (Side w : geometry::kSides) {
    const int k = geometry::index(w);
    const std::string quantity = w == Side::outer ? "outer_max_over_steady" : "inner_min_over_steady";
    const Spread f = spread_of(ratio_flexible[k]), r = spread_of(ratio_rigid[k]);
    out.measure(quantity, claims.at(quantity));
    out.report(quantity + "_std", f.std, "-");
    out.report(quantity + "_seed_min", f.min, "-");
    out.report(quantity + "_seed_max", f.max, "-");
    out.report("rigid_" + quantity, r.mean, "-");
    out.report("rigid_" + quantity + "_std", r.std, "-");
    out.report(std::string(geometry::name(w)) + "_steady_vertical_N", flexible.front().steady_vertical_N[k], "N");
    // The window's mean over the steady force: 1 unless the run drifts from its steady state.
    std::vector<double> mean_ratio;
    for (const RoughnessRun& run : flexible) {
      const auto f = settled(run.signals, run.signals[vertical(w)]);
      mean_ratio.push_back(std::accumulate(f.begin(), f.end(), 0.0) / f.size() / run.steady_vertical_N[k]);
    }
    out.report(std::string(geometry::name(w)) + "_mean_over_steady", spread_of(mean_ratio).mean, "-");
    out.report("rigid_" + std::string(geometry::name(w)) + "_steady_vertical_N", rigid.front().steady_vertical_N[k], "N");
  }

  for (Side w : geometry::kSides) {
    const int k = geometry::index(w);
    const std::string wheel(geometry::name(w));
    const auto force = [&](const RoughnessRun& r) -> const std::vector<double>& { return r.signals[vertical(w)]; };
    const auto height = [&](const RoughnessRun& r) -> const std::vector<double>& { return r.roughness_m[k]; };
    const auto lf = mean_band_levels(flexible, force, bands, 1e3);
    const auto lr = mean_band_levels(rigid, force, bands, 1e3);
    const auto lz = mean_band_levels(flexible, height, bands, 1e-6);
    // Figs. 8-9 may show the rough run's force or the part the roughness adds: both are read.
    const auto ld = mean_band_levels(flexible_added, force, bands, 1e3);
    out.measure(wheel + "_peak_band_Hz", claims.at(wheel + "_peak_band_Hz"));
    out.report("rigid_" + wheel + "_peak_band_Hz", peak_band_Hz(lr, bands), "Hz");
    out.report(wheel + "_rough_minus_smooth_peak_band_Hz", peak_band_Hz(ld, bands), "Hz");
    const double below = mean_abs_difference_dB(lf, lr, bands, false), above = mean_abs_difference_dB(lf, lr, bands, true);
    out.report(wheel + "_rigid_flexible_difference_below_1kHz_dB", below, "dB");
    out.report(wheel + "_rigid_flexible_difference_above_1kHz_dB", above, "dB");
    out.measure(wheel + "_models_differ_mainly_above_1kHz", claims.at(wheel + "_models_differ_mainly_above_1kHz"));
    harness::Table levels{wheel + "_bands", "Third-octave levels, " + wheel + " wheel (mean of the seeds' band mean squares)",
                          {"band_Hz", "flexible_dB_re_1kN", "flexible_rough_minus_smooth_dB_re_1kN", "rigid_dB_re_1kN",
                           "roughness_dB_re_1um"},
                          {}};
    for (std::size_t b = 0; b < bands.size(); ++b) {
      levels.rows.push_back({harness::format_fixed(bands[b].nominal(), 1), harness::format_fixed(lf[b], 2), harness::format_fixed(ld[b], 2), harness::format_fixed(lr[b], 2), harness::format_fixed(lz[b], 2)});
    }
    out.add_table(std::move(levels));
    out.add_figure(band_spectrum_figure(w, bands, lf, ld, lr, lz));
  }
  out.add_table(std::move(per_seed));
  out.add_figure(force_histories(flexible.front(), rigid.front(), "vertical",
                                 "Vertical contact forces, ISO 3095 random roughness, seed 1, curve at 150 km/h (cf. Fig. 5)", true));
  out.add_figure(force_histories(flexible.front(), rigid.front(), "lateral",
                                 "Lateral contact forces, ISO 3095 random roughness, seed 1 (cf. Fig. 6)", false));
  out.add_figure(force_histories(flexible.front(), rigid.front(), "longitudinal",
                                 "Longitudinal contact forces, ISO 3095 random roughness, seed 1 (cf. Fig. 7)", false));
  out.report("seeds", kSeeds, "-");
  out.report("analysed_record_s", s.run.duration_s - kSettle_s, "s");
  out.report_timing("flexible_real_time_factor", flexible.front().real_time_factor, "-");
  out.report_timing("rigid_real_time_factor", rigid.front().real_time_factor, "-");
  out.note("Each seed is " + harness::format_fixed(s.run.duration_s, 3) + " s of simulated time from the even track's steady state; the first " +
           harness::format_fixed(kSettle_s, 3) + " s (the roughness switching on) are left out. Band spectra: " + harness::format_fixed(kLowestBand_Hz, 1) +
           " Hz to " + harness::format_fixed(kHighestBand_Hz, 0) + " Hz, the mean of the seeds' band mean squares.");
  out.note("The roughness is the ISO 3095:2013 limit (the paper cites ISO 3095:2005); its longest band, 40 cm, is 104 Hz at "
           "150 km/h, so nothing excites the track below it but the sleeper passing (69 Hz) and the start.");
  const double sleeper_passing_Hz = s.run.speed_m_s / s.track.sleeper_spacing_m;
  out.report("sleeper_passing_Hz", sleeper_passing_Hz, "Hz");
  out.note("Sleeper passing (V/d = " + harness::format_fixed(sleeper_passing_Hz, 1) + " Hz) falls in the " +
           harness::format_fixed(signal::band_containing(sleeper_passing_Hz).nominal(), 0) +
           " Hz band: its response to the discrete supports is in the force spectra whatever the roughness.");
  out.note("The deck carries no [boundary]: the uncalibrated defaults (each seat half the axle load less the weight, no lateral "
           "force, no bogie offsets), so the steady state is not Table 2's; the checked quantities are ratios to the model's own "
           "steady state.");
  out.note("The band spectra of the flexible wheelset are read twice: the rough run's force (checked, as Figs. 8-9 are labelled) "
           "and the rough run less the smooth run of the same wheelset (reported, *_rough_minus_smooth_peak_band_Hz): the force the "
           "roughness adds, without the sleeper passing's deterministic response.");
  // Each point is the case's ten runs; one at a time only (13 points), since a hypercube of 64
  // would be 640 runs, beyond the bench's budget.
  validation::add_bands(out, ctx,
                        {"validation/excitation/random-roughness",
                         {"outer_max_over_steady", "inner_min_over_steady", "outer_peak_band_Hz", "inner_peak_band_Hz",
                          "outer_models_differ_mainly_above_1kHz"},
                         0, {}},
                        [](const harness::CaseContext& c) {
                          const simulation::Scenario p = deck::read_scenario(c.load_deck("validation/cases/curve-random-roughness.toml"));
                          return roughness_claims(run_seeds(p, false, c, 0, 2 * kSeeds), run_seeds(p, true, c, kSeeds, 2 * kSeeds));
                        });
  return out;
}

}  // namespace

harness::CaseTable excitation_roughness_cases() {
  return {
      {"validation/excitation/random-roughness",
       "ISO 3095 random roughness in the curve at 150 km/h, 5 seeds, flexible and rigid wheelset: extreme vertical "
       "forces and band spectra (Figs 5-9)",
       false, random_roughness,
       {"validation/cases/curve-random-roughness.toml"}},
  };
}

}  // namespace railvv::validation
