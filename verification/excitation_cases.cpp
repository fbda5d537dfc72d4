// Verification of the excitation layer (ids verification/excitation/...): random roughness
// realisations (eq. 42) against the ISO 3095 band levels, their determinism, and the rolling drop
// of the wheel flat.
#include "bench/case.hpp"

#include <bit>
#include <cmath>

#include "model/deck/scenario_deck.hpp"
#include "model/excitation/random_roughness.hpp"
#include "model/excitation/rolling_drop.hpp"
#include "model/signal/third_octave.hpp"
#include "model/simulation/simulation.hpp"
#include "model/simulation/steady_state.hpp"

namespace railvv::verification {

namespace {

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
  return {{"outer rail", [&e](double x) { return e.rail_height_m(geometry::Side::outer, x); }},
          {"inner rail", [&e](double x) { return e.rail_height_m(geometry::Side::inner, x); }},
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

// The rolling drop of the Section 5.3 flat (50 mm, l²/(16 R0) on R0 = 0.46 m) against an
// independent brute-force envelope, with its closed-form limits, and its depth and shape beside
// the radial deviation z that the paper's reading feeds to the contact.
harness::Outcome wheel_flat_rolling_drop(const harness::CaseContext& ctx) {
  const double R0 = 0.46, l = 0.05;
  const excitation::RoundedWheelFlat flat(l, R0, M_PI);
  const excitation::RollingDrop drop(flat);
  const double s0 = flat.first_impact_distance_m(), half_angle = 0.5 * l / R0;
  ctx.progress(0.2);

  // Brute force: the outline r(θ) = R0 + z(R0 θ) at 2^16 material angles over three flat lengths
  // around the centre (5e-6 rad apart: a sampled maximum is within R0 Δθ²/8 ~ 1.5e-12 m of the
  // true one; the round wheel beyond cannot be lowest, its points are lower the further from the
  // flat), and with the material angle φ under the centre the height h = max r cos(θ - φ).
  const int samples = 1 << 16;
  std::vector<double> theta(samples), r(samples);
  for (int i = 0; i < samples; ++i) {
    theta[i] = 3.0 * half_angle * (2.0 * i / (samples - 1) - 1.0);
    r[i] = R0 + flat.deviation_at_offset_m(R0 * theta[i]);
  }
  auto brute_drop_m = [&](double c) {
    double h = -INFINITY;
    for (int i = 0; i < samples; ++i) h = std::max(h, r[i] * std::cos(theta[i] - c / R0));
    return R0 - h;
  };
  double worst = 0.0, excess = -INFINITY, off_flat = 0.0;
  harness::Figure fig{"flat_and_rolling_drop", "Rounded 50 mm flat on R0 = 0.46 m: radial deviation z and rolling drop -D",
                      "distance from the flat's centre [mm]", "z and -D [mm]", harness::Figure::Axes::linear, {}, {}};
  harness::Series zs{"radial deviation z (flat_form = radial_deviation)", {}, {}, harness::Series::Style::lines};
  harness::Series ds{"rolling drop -D (flat_form = rolling_drop)", {}, {}, harness::Series::Style::lines};
  harness::Series bs{"brute-force envelope", {}, {}, harness::Series::Style::points};
  // 241 positions 0.25 mm apart over the flat and 5 mm beyond; none on the table's 25 um nodes but the centre.
  for (int k = -120; k <= 120; ++k) {
    const double c = k * 0.25e-3;
    const double D = -drop.deviation_m(s0 + c), z = -flat.radial_deviation_m(s0 + c), B = brute_drop_m(c);
    worst = std::max(worst, std::abs(D - B));
    if (std::abs(c) <= 0.5 * l) excess = std::max(excess, D - z);
    if (std::abs(c) >= 0.5 * l) off_flat = std::max(off_flat, std::abs(D));
    zs.x.push_back(c * 1e3);
    zs.y.push_back(-z * 1e3);
    ds.x.push_back(c * 1e3);
    ds.y.push_back(-D * 1e3);
    if (k % 4 == 0) {
      bs.x.push_back(c * 1e3);
      bs.y.push_back(-B * 1e3);
    }
  }
  for (double c : {0.5 * l, 0.03, 0.1, M_PI * R0}) off_flat = std::max({off_flat, std::abs(drop.deviation_m(s0 + c)), std::abs(drop.deviation_m(s0 - c))});
  ctx.progress(0.8);

  // Closed form of the centre depth: at φ = 0 the height is the maximum of (R0 + z(c)) cos(c/R0)
  // over c; by symmetry c = 0 or the pair ±c* where its derivative
  //   z'(c) cos(c/R0) - (R0 + z(c)) sin(c/R0) / R0,   z'(c) = (d/2) k sin(k c),  k = 2π/l,
  // vanishes on (0, l/2), found by bisection: present exactly when that derivative is positive
  // just right of 0, i.e. when the dip curves more than the wheel.
  const double d = flat.depth_m(), kw = 2.0 * M_PI / l;
  auto height = [&](double c) { return (R0 + flat.deviation_at_offset_m(c)) * std::cos(c / R0); };
  auto dheight = [&](double c) {
    return 0.5 * d * kw * std::sin(kw * c) * std::cos(c / R0) - (R0 + flat.deviation_at_offset_m(c)) * std::sin(c / R0) / R0;
  };
  double a = 1e-7, b = 0.5 * l;
  const bool bridges = dheight(a) > 0.0;
  if (bridges) {
    for (int i = 0; i < 200; ++i) (dheight(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
  }
  const double contact_c = bridges ? 0.5 * (a + b) : 0.0;
  const double closed_depth = R0 - std::max(height(0.0), height(contact_c));

  // Widths at half depth (where the drop and z fall to half their own depth), from the table.
  auto half_depth_width_m = [&](const std::function<double(double)>& depth_at, double depth) {
    double lo = 0.0, hi = 0.5 * l;  // depth_at falls from its centre value to 0 at l/2
    for (int i = 0; i < 100; ++i) (depth_at(0.5 * (lo + hi)) > 0.5 * depth ? lo : hi) = 0.5 * (lo + hi);
    return 2.0 * 0.5 * (lo + hi);
  };
  const double drop_width = half_depth_width_m([&](double c) { return -drop.deviation_m(s0 + c); }, drop.depth_m());
  const double z_width = half_depth_width_m([&](double c) { return -flat.radial_deviation_m(s0 + c); }, d);

  harness::Outcome out;
  out.measure("rolling_drop_max_difference_from_brute_force_m", worst);
  out.measure("rolling_drop_excess_over_radial_deviation_m", excess);
  out.measure("rolling_drop_off_the_flat_m", off_flat);
  out.measure("rolling_drop_centre_depth_m", drop.depth_m(), closed_depth);
  out.report("radial_deviation_depth_m", d, "m");
  out.report("rolling_drop_depth_m", drop.depth_m(), "m");
  out.report("rolling_drop_depth_over_radial_deviation_depth", drop.depth_m() / d, "-");
  out.report("critical_depth_m", l * l / (2.0 * M_PI * M_PI * R0), "m");
  out.report("centre_bridge_contact_offset_m", contact_c, "m");
  out.report("radial_deviation_width_at_half_depth_m", z_width, "m");
  out.report("rolling_drop_width_at_half_depth_m", drop_width, "m");
  out.report("radial_deviation_at_10mm_m", -flat.radial_deviation_m(s0 + 0.01), "m");
  out.report("rolling_drop_at_10mm_m", -drop.deviation_m(s0 + 0.01), "m");
  fig.series = {std::move(zs), std::move(ds), std::move(bs)};
  out.add_figure(std::move(fig));
  out.note("The radial deviation z is the outline's depth under the wheel centre; the rolling drop D is how far the centre falls "
           "when that outline rolls over a rigid straight rail (model/excitation/rolling_drop.hpp), the input of "
           "[excitation] flat_form = \"rolling_drop\". The wheel bridges the hollow's centre on two points and rests on the "
           "flanks further along than the nominal contact point, so D is shallower and narrower than z.");
  return out;
}

}  // namespace

harness::CaseTable excitation_cases() {
  return {
      {"verification/excitation/iso3095-realisation",
       "Random roughness (eq. 42) reproduces the ISO 3095 band levels for 5 seeds on both rails",
       true, iso3095_realisations},
      {"verification/excitation/determinism",
       "Random roughness runs: the same seed gives bitwise the same signals; another seed another realisation "
       "with the same band levels",
       true, determinism},
      {"verification/excitation/wheel-flat-rolling-drop",
       "Rolling drop of the Section 5.3 flat: equals a brute-force envelope of its outline over a rigid rail, "
       "never deeper than the radial deviation, zero off the flat; its depth and shape beside z",
       true, wheel_flat_rolling_drop},
  };
}

}  // namespace railvv::verification
