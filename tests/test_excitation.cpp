#define BOOST_TEST_MODULE excitation
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "model/deck/excitation_deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/excitation/excitation.hpp"
#include "model/signal/spectrum.hpp"
#include "model/signal/third_octave.hpp"

using namespace railvv;
namespace fs = std::filesystem;
namespace tt = boost::test_tools;

namespace {

const fs::path kIso = deck::source_dir() / "references/excitation/iso3095_rail_roughness_limit.csv";

constexpr char kModule[] = "excitation";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

fs::path scratch_file(const std::string& name, const std::string& text) {
  const fs::path p = test::scratch_dir(kModule) / name;
  std::ofstream(p) << text;
  return p;
}

using test::error_of;

std::vector<double> sample(const excitation::CosineProfile& p, double step, std::size_t n) {
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = p.height_m(i * step);
  return z;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(third_octave)

BOOST_AUTO_TEST_CASE(band_centres_and_nominal_values) {
  const auto bands = signal::third_octave_bands(20.0, 20000.0);
  BOOST_TEST(bands.size() == 31u);
  BOOST_TEST(bands.front().nominal() == 20.0);
  BOOST_TEST(bands.back().nominal() == 20000.0);
  BOOST_TEST(signal::band_containing(1000.0).centre == 1000.0, tt::tolerance(1e-12));
  BOOST_TEST(signal::band_containing(1000.0).nominal() == 1000.0);
  BOOST_TEST(signal::band_containing(1260.0).nominal() == 1250.0);
  // The wavelength band 6.3 cm is the wavenumber band 15.85 /m.
  BOOST_TEST(signal::third_octave_band(-signal::band_containing(1.0 / 0.063).index).nominal() == 0.063,
             tt::tolerance(1e-12));
  for (const auto& b : bands) BOOST_TEST(b.upper / b.lower == std::pow(10.0, 0.1), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(sine_at_band_centre_gives_half_amplitude_squared) {
  const double fs = 16384.0, amplitude = 3.0;
  std::vector<double> x(1 << 15);
  const auto bands = signal::third_octave_bands(50.0, 4000.0);
  for (const auto& b : bands) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = amplitude * std::sin(2 * M_PI * b.centre * i / fs + 0.3);
    const auto ms = signal::band_mean_square(x, fs, bands);
    double total = 0.0;
    for (double m : ms) total += m;
    const std::size_t k = &b - bands.data();
    BOOST_TEST(ms[k] == amplitude * amplitude / 2, tt::tolerance(0.01));
    BOOST_TEST(total == amplitude * amplitude / 2, tt::tolerance(0.01));
  }
}

BOOST_AUTO_TEST_CASE(welch_psd_integrates_to_variance) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 2.0);
  std::vector<double> x(1 << 16);
  for (double& v : x) v = normal(rng);
  const auto p = signal::welch_psd(x, 1000.0, 1024);
  double integral = 0.0;
  for (std::size_t k = 0; k < p.density.size(); ++k) integral += p.density[k] * (1000.0 / 1024);
  BOOST_TEST(integral == 4.0, tt::tolerance(0.03));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(roughness)

BOOST_AUTO_TEST_CASE(iso3095_table_is_read) {
  const auto s = excitation::read_band_spectrum(kIso);
  BOOST_TEST(s.wavelength_m.size() == 22u);
  BOOST_TEST(s.wavelength_m.front() == 0.40);
  BOOST_TEST(s.level_dB_re_1um(8) == 0.9, tt::tolerance(1e-9));  // the 6.3 cm band
}

BOOST_AUTO_TEST_CASE(same_seed_same_profile_other_seed_other_profile) {
  const auto s = excitation::read_band_spectrum(kIso);
  excitation::RandomRoughnessOptions o;
  o.seed = 11;
  const auto a = excitation::random_roughness(s, o, 0), b = excitation::random_roughness(s, o, 0);
  const auto inner = excitation::random_roughness(s, o, 1);
  o.seed = 12;
  const auto c = excitation::random_roughness(s, o, 0);
  BOOST_TEST(a.height_m(1.234) == b.height_m(1.234));  // bitwise
  BOOST_TEST(a.height_m(1.234) != c.height_m(1.234));
  BOOST_TEST(a.height_m(1.234) != inner.height_m(1.234));
  BOOST_TEST(a.rms_m() == c.rms_m(), tt::tolerance(1e-12));  // same band levels
}

BOOST_AUTO_TEST_CASE(realisation_reproduces_band_levels) {
  const auto s = excitation::read_band_spectrum(kIso);
  {
    // One cosine per band (eq. 42): exact band levels on any record long enough to resolve them.
    // With several per band, close wavenumbers beat over a finite record; their band rms is
    // exact only in expectation.
    excitation::RandomRoughnessOptions o;
    const auto p = excitation::random_roughness(s, o, 0);
    const double step = 0.5e-3;
    const auto z = sample(p, step, 1 << 18);  // 131 m
    const auto bands = signal::third_octave_bands(1.0 / 0.45, 1.0 / 0.0028);
    const auto ms = signal::band_mean_square(z, 1.0 / step, bands);
    for (std::size_t i = 0; i < s.wavelength_m.size(); ++i) {
      const auto b = signal::band_containing(1.0 / s.wavelength_m[i]);
      const std::size_t j = b.index - bands.front().index;
      BOOST_TEST(10 * std::log10(ms[j]) - 20 * std::log10(s.rms_m[i]) == 0.0, tt::tolerance(0.1));
    }
  }
}

BOOST_AUTO_TEST_CASE(wheel_roughness_is_periodic_on_the_circumference_and_its_own_stream) {
  auto t = deck::Deck::parse("[excitation]\nkind = \"random\"\nwheel_spectrum = \"ISO3095\"\nseed = 5\n", "w.toml").root();
  const auto e = excitation::build_excitation(deck::read_excitation(t), 0.46);
  const double circumference = 2 * M_PI * 0.46;
  BOOST_TEST(e.wheel_profile().components().size() == 22u);
  BOOST_TEST(e.wheel_profile().rms_m() == e.rail_profile(geometry::Side::outer).rms_m(), tt::tolerance(0.02));
  for (double s : {0.1, 1.3, 2.7}) {
    BOOST_TEST(std::abs(e.wheel_radial_deviation_m(s + 3 * circumference) - e.wheel_radial_deviation_m(s)) < 1e-12);
    BOOST_TEST(e.wheel_radial_deviation_m(s) != e.rail_height_m(geometry::Side::outer, s));
    BOOST_TEST(e.wheel_radial_deviation_m(s) != e.rail_height_m(geometry::Side::inner, s));
  }
  // Every wavelength a whole fraction of the circumference, inside its third-octave band.
  const auto iso = excitation::read_band_spectrum(kIso);
  for (std::size_t j = 0; j < iso.wavelength_m.size(); ++j) {
    const double wavelength = e.wheel_profile().components()[j].wavelength_m();
    const double order = circumference / wavelength;
    BOOST_TEST(std::abs(order - std::round(order)) < 1e-9);
    BOOST_TEST(signal::band_containing(1.0 / wavelength).index == signal::band_containing(1.0 / iso.wavelength_m[j]).index);
  }
  auto none = deck::Deck::parse("[excitation]\nkind = \"random\"\n", "n.toml").root();
  BOOST_TEST(excitation::build_excitation(deck::read_excitation(none), 0.46).wheel_radial_deviation_m(0.3) == 0.0);
}

BOOST_AUTO_TEST_CASE(slope_is_the_derivative) {
  excitation::CosineProfile p;
  p.add(2e-6, 0.06, 0.4);
  p.add(1e-6, 0.02, 1.0);
  const double h = 1e-7, x = 0.37;
  BOOST_TEST(p.slope(x) == (p.height_m(x + h) - p.height_m(x - h)) / (2 * h), tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(profile_analysis_recovers_a_known_band) {
  std::string csv = "distance_m,height_m\n";
  for (int i = 0; i < 20000; ++i) {
    const double x = i * 1e-3;
    std::ostringstream row;
    row.precision(17);
    row << x << "," << 2e-6 * std::cos(2 * M_PI * x / 0.063) << "\n";
    csv += row.str();
  }
  const auto s = excitation::spectrum_of_profile(scratch_file("profile.csv", csv), 0.004, 0.4);
  double best = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < s.rms_m.size(); ++i) {
    if (s.rms_m[i] > best) best = s.rms_m[i], at = i;
  }
  BOOST_TEST(s.wavelength_m[at] == 0.063, tt::tolerance(1e-9));
  BOOST_TEST(best == 2e-6 / std::sqrt(2.0), tt::tolerance(0.02));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_spectra)

BOOST_AUTO_TEST_CASE(non_monotonic_wavelengths) {
  const auto m = error_of([] {
    excitation::read_band_spectrum(scratch_file("nm.csv", "wavelength_cm,L_dB_re_1um\n10,1\n8,1\n9,1\n"));
  });
  BOOST_TEST(m.find("nm.csv:4: wavelengths must be strictly monotonic") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(negative_amplitude) {
  const auto m = error_of([] { excitation::read_band_spectrum(scratch_file("neg.csv", "wavelength_m,rms_m\n0.1,1e-6\n0.08,-1e-6\n")); });
  BOOST_TEST(m.find("neg.csv:3: column 'rms_m': an amplitude must be >= 0") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(missing_level_column) {
  const auto m = error_of([] { excitation::read_band_spectrum(scratch_file("nolevel.csv", "wavelength_m,height\n0.1,1\n")); });
  BOOST_TEST(m.find("expected exactly one level column") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(profile_shorter_than_longest_wavelength) {
  std::string csv = "distance_m,height_m\n";
  for (int i = 0; i < 100; ++i) csv += std::to_string(i * 1e-3) + ",0\n";
  const auto m = error_of([&] { excitation::spectrum_of_profile(scratch_file("short.csv", csv), 0.004, 0.4); });
  BOOST_TEST(m.find("shorter than the longest wavelength asked for") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(nan_in_band_file) {
  const auto m = error_of([] { excitation::read_band_spectrum(scratch_file("nan.csv", "wavelength_m,rms_m\n0.1,nan\n")); });
  BOOST_TEST(m.find("nan.csv:2:") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(wheel_flat)

BOOST_AUTO_TEST_CASE(rounded_flat_geometry) {
  // d = l²/(16 R0): 50 mm on 0.46 m is 0.3397 mm (reference-data/wheel_flat.md).
  const excitation::RoundedWheelFlat flat(0.05, 0.46, M_PI);
  BOOST_TEST(flat.depth_m() == 0.3397e-3, tt::tolerance(1e-3));
  const double s0 = flat.first_impact_distance_m();
  BOOST_TEST(s0 == M_PI * 0.46, tt::tolerance(1e-12));
  BOOST_TEST(flat.radial_deviation_m(s0) == -flat.depth_m(), tt::tolerance(1e-12));
  BOOST_TEST(flat.radial_deviation_m(s0 + 0.025) == 0.0, tt::tolerance(1e-12));
  BOOST_TEST(flat.radial_deviation_m(s0 + 0.03) == 0.0);
  BOOST_TEST(flat.radial_deviation_m(s0 + 2 * M_PI * 0.46) == flat.radial_deviation_m(s0), tt::tolerance(1e-9));
  const double h = 1e-7, s = s0 + 0.01;
  BOOST_TEST(flat.slope(s) == (flat.radial_deviation_m(s + h) - flat.radial_deviation_m(s - h)) / (2 * h),
             tt::tolerance(1e-5));
}

BOOST_AUTO_TEST_CASE(a_flat_of_another_depth) {
  // The paper's "approximately 1/1000 of the wheel radius": 0.46 mm on R0 0.46 m.
  const excitation::RoundedWheelFlat flat(0.05, 0.46, M_PI, 0.46e-3);
  BOOST_TEST(flat.depth_m() == 0.46e-3);
  BOOST_TEST(flat.radial_deviation_m(flat.first_impact_distance_m()) == -0.46e-3, tt::tolerance(1e-12));
  // The sharp flat l²/(8 R0) = 0.679 mm is the deepest; deeper, or zero, is refused.
  BOOST_TEST(excitation::RoundedWheelFlat(0.05, 0.46, M_PI, 0.05 * 0.05 / (8 * 0.46)).depth_m() == 0.6793e-3,
             tt::tolerance(1e-4));
  BOOST_TEST(error_of([] { excitation::RoundedWheelFlat(0.05, 0.46, M_PI, 0.7e-3); }).find("sharp flat") != std::string::npos);
  BOOST_TEST(error_of([] { excitation::RoundedWheelFlat(0.05, 0.46, M_PI, 0.0); }).find("must be > 0") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(flat_longer_than_a_tenth_of_the_circumference) {
  BOOST_TEST(error_of([] { excitation::RoundedWheelFlat(0.30, 0.46, 0.0); }).find("exceeds a tenth") !=
             std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(rolling_drop)

// The brute-force envelope, independent of RollingDrop's scan and refinement: the whole outline
// sampled densely in polar form, r_i = R0 + z(R0 θ_i) at 2^18 angles (2.4e-5 rad apart: a
// sampled maximum is within R0 Δθ²/8 ~ 3e-11 m of the true one), as Cartesian points; with the
// material point at arc s under the centre, point i lies at θ_i - s/R0 from the downward vertical
// and r_i cos(θ_i - s/R0) below the centre, and the lowest point sets the centre's height.
struct BruteForceEnvelope {
  explicit BruteForceEnvelope(const excitation::RoundedWheelFlat& flat) : R0(flat.radius_m()) {
    for (int i = 0; i < kPoints; ++i) {
      const double theta = 2.0 * M_PI * i / kPoints;
      const double r = R0 + flat.radial_deviation_m(R0 * theta);
      cos_part.push_back(r * std::cos(theta));
      sin_part.push_back(r * std::sin(theta));
    }
  }
  double drop_m(double s) const {
    const double phi = s / R0, c = std::cos(phi), sn = std::sin(phi);
    double lowest = -INFINITY;
    for (int i = 0; i < kPoints; ++i) lowest = std::max(lowest, cos_part[i] * c + sin_part[i] * sn);
    return R0 - lowest;
  }
  static constexpr int kPoints = 1 << 18;
  double R0;
  std::vector<double> cos_part, sin_part;
};

BOOST_AUTO_TEST_CASE(matches_the_brute_force_envelope) {
  for (double depth_m : {excitation::RoundedWheelFlat::rounded_depth_m(0.05, 0.46), 0.2e-3, 0.6e-3}) {
    const excitation::RoundedWheelFlat flat(0.05, 0.46, 1.0, depth_m);
    const excitation::RollingDrop drop(flat);
    const BruteForceEnvelope brute(flat);
    const double s0 = flat.first_impact_distance_m();
    double worst = 0.0;
    // 397 positions over the flat and 5 mm beyond, not on the table's nodes (step 0.151 mm).
    for (double c = -0.030; c <= 0.030; c += 1.51e-4) worst = std::max(worst, std::abs(-drop.deviation_m(s0 + c) - brute.drop_m(s0 + c)));
    BOOST_TEST_MESSAGE("depth " << depth_m << " m: worst |D - brute force| " << worst << " m");
    // 1 um is the bound the input needs (three orders below the drop); the table's interpolation
    // (~2e-10 m, RollingDrop's header) and the brute force's sampling (3e-11 m) allow 1 nm.
    BOOST_TEST(worst < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(closed_form_limits) {
  const excitation::RoundedWheelFlat flat(0.05, 0.46, M_PI);
  const excitation::RollingDrop drop(flat);
  const double s0 = flat.first_impact_distance_m(), C = 2 * M_PI * 0.46;
  // Off the flat the wheel is round: no drop, exactly, beyond the edges and half a revolution
  // away; at the edges to round-off (s0 + l/2 may land a round-off inside the flat).
  for (double c : {0.026, -0.026, -0.1, 0.5 * C}) BOOST_TEST(drop.deviation_m(s0 + c) == 0.0);
  for (double c : {-0.025, 0.025}) BOOST_TEST(std::abs(drop.deviation_m(s0 + c)) < 1e-15);
  BOOST_TEST(drop.deviation_m(s0 + C + 0.01) == drop.deviation_m(s0 + 0.01), tt::tolerance(1e-12));
  // The drop never exceeds the radial deviation (θ = φ is one of the points the max runs over);
  // linear interpolation between nodes may exceed it by its own error, ~2e-10 m.
  double excess = -INFINITY;
  for (double c = -0.025; c <= 0.025; c += 1e-5) excess = std::max(excess, flat.radial_deviation_m(s0 + c) - drop.deviation_m(s0 + c));
  BOOST_TEST(excess < 1e-9);
  // ... and it is non-negative: the outline lies within the round wheel (r <= R0, cos <= 1).
  double highest = -INFINITY;
  for (double c = -0.025; c <= 0.025; c += 1e-5) highest = std::max(highest, drop.deviation_m(s0 + c));
  BOOST_TEST(highest <= 0.0);
  // Depth under the centre. Small angles: r cos θ = R0 + z - c²/(2 R0) + e, c = R0 θ, with
  // e = -z θ²/2 + R0 θ⁴/24 > 0 neglected, so D(0) ~ -max over c of [z(c) - c²/(2 R0)], to within e at
  // the maximiser c*. The maximum is at c = 0 while the dip curves less than the wheel,
  // d <= l²/(2π² R0), and on the shoulders beyond.
  const double l = 0.05, R0 = 0.46, k = 2 * M_PI / l, critical_m = l * l / (2 * M_PI * M_PI * R0);
  BOOST_TEST(critical_m == 0.2753e-3, tt::tolerance(1e-3));
  struct SmallAngle {
    double depth_m, neglected_m;
  };
  auto small_angle = [&](double d) {
    // f'(c) = -c/R0 + (d k / 2) sin(k c) = 0 on (0, l/2) by bisection; none there below critical.
    auto fp = [&](double c) { return -c / R0 + 0.5 * d * k * std::sin(k * c); };
    if (d <= critical_m) return SmallAngle{d, 0.0};
    double a = 1e-9, b = 0.5 * l;
    for (int i = 0; i < 200; ++i) (fp(0.5 * (a + b)) > 0 ? a : b) = 0.5 * (a + b);
    const double c = 0.5 * (a + b), z = 0.5 * d * (1 + std::cos(k * c)), th = c / R0;
    return SmallAngle{z + c * c / (2 * R0), z * th * th / 2 + R0 * std::pow(th, 4) / 24};
  };
  for (double d : {0.1e-3, 0.2e-3, 0.98 * critical_m, flat.depth_m(), 0.46e-3, 0.6e-3}) {
    const excitation::RollingDrop dd(excitation::RoundedWheelFlat(l, R0, M_PI, d));
    const SmallAngle sa = small_angle(d);
    BOOST_TEST_MESSAGE("d " << d << " m: D(0) " << dd.depth_m() << " m, small-angle " << sa.depth_m << " m, neglected " << sa.neglected_m);
    // Above the exact D by at most the neglected terms (10 % for their own next order).
    BOOST_TEST(sa.depth_m - dd.depth_m() >= -1e-12);
    BOOST_TEST(sa.depth_m - dd.depth_m() <= 1.1 * sa.neglected_m + 1e-12);
    // Below the critical depth (less 1 %: the exact r cos θ moves it by l²/(2π² R0²) ~ 6e-4) the
    // point under the centre is the lowest.
    if (d < 0.99 * critical_m) BOOST_TEST(std::abs(dd.depth_m() - d) < 1e-15);
    if (d > 1.01 * critical_m) BOOST_TEST(dd.depth_m() < d - 1e-7);  // it bridges the hollow
  }
  // The default flat: 0.330 mm under 0.340 mm, and markedly less on the flanks (D ~ |z| - R0 z'²/2).
  BOOST_TEST(drop.depth_m() == 0.3301e-3, tt::tolerance(1e-3));
  const double z10 = -flat.radial_deviation_m(s0 + 0.01), zp = flat.slope(s0 + 0.01);
  BOOST_TEST(-drop.deviation_m(s0 + 0.01) == z10 - R0 * zp * zp / 2, tt::tolerance(0.05));
  // The slope is the table's secant: a central difference within one cell.
  const double s = s0 + 0.0101234, h = 1e-7;
  BOOST_TEST(drop.slope(s) == (drop.deviation_m(s + h) - drop.deviation_m(s - h)) / (2 * h), tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(deck_key_and_default) {
  const auto parse = [](const std::string& extra) {
    return deck::read_excitation(deck::Deck::parse("[excitation]\nkind = \"wheel_flat\"\n" + extra, "f.toml").root());
  };
  const auto paper = excitation::build_excitation(parse(""), 0.46);
  const auto rolled = excitation::build_excitation(parse("flat_form = \"rolling_drop\"\n"), 0.46);
  BOOST_TEST(!paper.rolling_drop().has_value());
  BOOST_TEST_REQUIRE(rolled.rolling_drop().has_value());
  const double s0 = paper.flat()->first_impact_distance_m();
  for (double c = -0.03; c <= 0.03; c += 1e-3) {
    // Default: the radial deviation itself, bitwise.
    BOOST_TEST(paper.wheel_radial_deviation_m(s0 + c) == paper.flat()->radial_deviation_m(s0 + c));
    BOOST_TEST(rolled.wheel_radial_deviation_m(s0 + c) == rolled.rolling_drop()->deviation_m(s0 + c));
    BOOST_TEST(rolled.wheel_radial_slope(s0 + c) == rolled.rolling_drop()->slope(s0 + c));
  }
  // No flat: nothing to drop into, whatever the form.
  const auto none = deck::read_excitation(deck::Deck::parse("[excitation]\nflat_form = \"rolling_drop\"\n", "n.toml").root());
  const auto e = excitation::build_excitation(none, 0.46);
  BOOST_TEST(!e.rolling_drop().has_value());
  BOOST_TEST(e.wheel_radial_deviation_m(0.3) == 0.0);
  const std::string m = error_of([&] { parse("flat_form = \"envelope\"\n"); });
  BOOST_TEST(m.find("'excitation.flat_form'") != std::string::npos, m);
  BOOST_TEST(m.find("f.toml:3:") != std::string::npos, m);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(excitation_deck)

BOOST_AUTO_TEST_CASE(defaults_corrugation_and_random) {
  auto t = deck::Deck::parse("[excitation]\nkind = \"corrugation\"\n", "c.toml").root();
  const auto o = deck::read_excitation(t);
  const auto e = excitation::build_excitation(o, 0.46);
  BOOST_TEST(e.rail_height_m(geometry::Side::outer, 0.0) == 2.42e-6, tt::tolerance(1e-12));
  auto r = deck::Deck::parse("[excitation]\nkind = \"random\"\nseed = 3\n", "r.toml").root();
  const auto ro = deck::read_excitation(r);
  BOOST_TEST(ro.random.seed == 3u);
  BOOST_TEST(excitation::build_excitation(ro, 0.46).rail_profile(geometry::Side::inner).components().size() == 22u);
}

BOOST_AUTO_TEST_CASE(errors_name_the_key) {
  auto t = deck::Deck::parse("[excitation]\nkind = \"flat\"\n", "c.toml").root();
  BOOST_TEST(error_of([&] { deck::read_excitation(t); }).find("'excitation.kind'") != std::string::npos);
  auto u = deck::Deck::parse("[excitation]\nspectrum = \"nope.csv\"\n", "c.toml").root();
  BOOST_TEST(error_of([&] { deck::read_excitation(u); }).find("no such file \"nope.csv\"") != std::string::npos);
  auto v = deck::Deck::parse("[excitation]\namplitude_m = -1e-6\n", "c.toml").root();
  BOOST_TEST(error_of([&] { deck::read_excitation(v); }).find("c.toml:2:") != std::string::npos);
  // A flat deeper than the sharp one of its length on the deck's wheel: the key and its line.
  const std::string deep = error_of([] {
    deck::read_scenario(deck::Deck::parse("[excitation]\nkind = \"wheel_flat\"\nflat_depth_m = 0.9e-3\n", "f.toml"));
  });
  BOOST_TEST(deep.find("f.toml:3:") != std::string::npos, deep);
  BOOST_TEST(deep.find("'excitation.flat_depth_m'") != std::string::npos, deep);
  BOOST_TEST(deep.find("sharp flat") != std::string::npos, deep);
}

BOOST_AUTO_TEST_SUITE_END()
