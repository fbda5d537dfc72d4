// The bench judging a deliberately simpler, independent track code (tests/independent_model/: an
// Euler-Bernoulli rail ring on discrete supports, vertical only; docs/external-results.md#worked-example-a-simpler-code):
// `railvv export`, the code run on the scenarios, `railvv bench --results`, and every verdict
// checked against what physics predicts for an Euler-Bernoulli rail.
//
// The predictions come from Euler-Bernoulli theory, not from the runs: the span frequencies in
// closed form below, and the Euler-Bernoulli limit of the bench's own closed forms (the infinite beam
// on a continuous foundation and on periodic supports, verification/track_closed_forms.hpp) with the
// shear stiffness made 1e6 times the rail's and no rotary inertia, so the rail bends as an
// Euler-Bernoulli beam to 1e-6 at the bay's wavenumbers (E I k^2 / kappa G A at k = pi/d). Each
// prediction carries an uncertainty (what separates a ring of discrete supports from that closed
// form, the bench's own argument for railvv against the same reference); the expected verdict is
// FAIL when the prediction misses the reference by more than the tolerance plus that uncertainty,
// PASS when by less than the tolerance minus it, and the test fails as undecided in between. The
// code's measured values must lie within that uncertainty of the prediction.
#define BOOST_TEST_MODULE independent_model
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"
#include "tests/results_json.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/results_request.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/track_deck.hpp"
#include "verification/track_closed_forms.hpp"

namespace {

using namespace railvv;
using test::case_of;
namespace cf = verification::track_cf;
using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr char kModule[] = "independent_model";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

std::filesystem::path scratch(const std::string& name) { return test::scratch_dir(kModule) / name; }

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

int run(const std::string& command, const std::string& log) {
  const int status = std::system((command + " > " + scratch(log).string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string independent_track() { return test::environment_path("RAILVV_INDEPENDENT_TRACK"); }

// The cases the simpler code can give: the track's frequency-domain cases but modal truncation,
// which asks for lateral receptances (and sleeper-passing, which takes no external results).
const std::string kJudged = "'verification/track/[cps]*'";

// Exported once, run once, judged once for the whole module.
struct Round {
  Round() {
    exported = scratch("exported");
    report = scratch("report");
    export_rc = run(test::railvv_binary() + " export 'verification/track/*' --out " + exported.string(), "export.log");
    code_rc = run(independent_track() + " " + exported.string(), "independent.log");
    bench_rc = run(test::railvv_binary() + " bench --quick --no-figures --jobs 2 --only " + kJudged + " --results " +
                       exported.string() + " --report " + report.string(),
                   "bench.log");
    if (bench_rc == 0 || bench_rc == 1) results = test::results_of(report);
  }
  std::filesystem::path exported, report;
  int export_rc = -1, code_rc = -1, bench_rc = -1;
  nlohmann::json results;
};

const Round& round_trip() {
  static const Round r;
  return r;
}

track::TrackOptions exported_track(const std::string& case_name, const std::string& deck) {
  return deck::read_track(deck::Deck::load(round_trip().exported / "verification/track" / case_name / deck).root());
}

// The rail of the exported decks as the bench's closed forms see it (Timoshenko), and its
// Euler-Bernoulli limit: shear stiffness 1e6 times the rail's, no rotary inertia.
cf::Beam timoshenko_rail() { return cf::vertical_beam(track::RailSection::load(exported_track("pinned-pinned", "track.toml").rail_file)); }
cf::Beam euler_limit(cf::Beam b) {
  b.kGA *= 1e6;
  b.rhoI = 0.0;
  return b;
}

// First frequency of a simply supported span of length d, k = pi/d, in closed form.
double euler_span_Hz(const cf::Beam& b, double d) {
  const double k = std::numbers::pi / d;
  return k * k * std::sqrt(b.EI / b.rhoA) / kTwoPi;
}
// Timoshenko (1921): rhoA rhoI w^4 - (rhoA (EI k^2 + kGA) + rhoI kGA k^2) w^2 + EI kGA k^4 = 0, the
// lower root; shear and rotary inertia make the span softer than Euler-Bernoulli's, the more so the
// shorter the wavelength against the rail's height.
double timoshenko_span_Hz(const cf::Beam& b, double d) {
  const double k = std::numbers::pi / d;
  const double a = b.rhoA * b.rhoI, q = b.rhoA * (b.EI * k * k + b.kGA) + b.rhoI * b.kGA * k * k,
               c = b.EI * b.kGA * k * k * k * k;
  return std::sqrt(2.0 * c / (q + std::sqrt(q * q - 4.0 * a * c))) / kTwoPi;  // the lower root, also for rhoI = 0
}

// What Euler-Bernoulli theory says a check's measured value is, within `uncertainty` (its units).
struct Prediction {
  double value = 0.0;
  double uncertainty = 0.0;
  std::string why;
};

// The infinite Euler-Bernoulli rail (loss factor 2 zeta: railvv's and the code's modal damping at
// each mode's resonance) on the configured track's periodic supports, at x from a support.
std::function<cd(double)> euler_periodic(const cf::Beam& euler, const track::TrackOptions& o, double x) {
  return [euler, o, x](double f) {
    const double w = kTwoPi * f;
    return cf::periodic_support_receptance(euler, 2.0 * o.rail_modal_damping, o.sleeper_spacing_m,
                                           cf::support_per_rail(o).stiffness(w), w, x, x);
  };
}

// The foundation of a track per metre of rail (each support's pad, half sleeper and bed over its bay).
cf::Foundation per_metre(const track::TrackOptions& o) {
  cf::Foundation f = cf::support_per_rail(o);
  const double d = o.sleeper_spacing_m;
  return {f.pad_stiffness / d, f.pad_damping / d, f.sleeper_mass / d, f.ballast_stiffness / d, f.ballast_damping / d};
}

cd continuous_receptance(const cf::Beam& rail, const cf::Foundation& f, double f_Hz) {
  const double w = kTwoPi * f_Hz;
  return cf::timoshenko_foundation_receptance(rail, f.stiffness(w), w, 0.0);
}

std::map<std::string, Prediction> predictions() {
  std::map<std::string, Prediction> p;
  const cf::Beam timoshenko = timoshenko_rail(), euler = euler_limit(timoshenko);
  const track::TrackOptions table1 = exported_track("pinned-pinned", "track.toml");
  const double d = table1.sleeper_spacing_m, f_euler = euler_span_Hz(euler, d);
  const double lo = 0.7 * f_euler, hi = 1.3 * f_euler;  // the window the code searches, about its own span
  p["pinned-pinned/rigid_support_pinned_pinned_Hz"] = {
      f_euler, 0.005 * f_euler,
      "the span's sin(pi x/d) has nodes at every rigid support: the Euler-Bernoulli span frequency, 33 % above "
      "Timoshenko's (shear and rotary inertia soften a 0.6 m span of a 172 mm rail); damping and background shift "
      "the peak by < 0.5 % (the bench's own argument)"};
  const double peak = cf::argmax([&](double f) { return std::abs(euler_periodic(euler, table1, 0.5 * d)(f)); }, lo, hi, 600);
  const std::string periodic = ": infinite Euler-Bernoulli rail on the same periodic supports; ring of 70 bays vs "
                               "infinite beam < 0.01 %, modal vs hysteretic damping < 0.15 % (the bench's argument)";
  p["pinned-pinned/table1_mid_span_peak_Hz"] = {peak, 0.01 * peak, "the mid-span peak" + periodic};
  p["pinned-pinned/table1_mid_span_peak_vs_simply_supported_Hz"] = p["pinned-pinned/table1_mid_span_peak_Hz"];
  const double trough = cf::argmax([&](double f) { return -std::abs(euler_periodic(euler, table1, 0.0)(f)); }, lo, hi, 600);
  p["pinned-pinned/table1_over_sleeper_antiresonance_Hz"] = {trough, 0.01 * trough, "the over-sleeper anti-resonance" + periodic};

  // The worst deviation of the Euler-Bernoulli rail on the continuous foundation from the Timoshenko
  // rail on it, over the case's grid; the code's supports every 0.075 m and its 42 m ring move its
  // curve from the continuous one by less than the bench's 2 % (its allowance for railvv).
  const track::TrackOptions smeared = exported_track("continuous-limit", "track_smeared_undamped.toml");
  double worst = 0.0;
  for (double f : harness::ResultsGrid{harness::ResultsGrid::Spacing::logarithmic, 50.0, 1500.0, 300}.values()) {
    const cd t = continuous_receptance(timoshenko, per_metre(smeared), f);
    worst = std::max(worst, std::abs(continuous_receptance(euler, per_metre(smeared), f) - t) / std::abs(t));
  }
  p["continuous-limit/max_rel_deviation_50_1500Hz"] = {
      worst, 0.02, "Euler-Bernoulli against Timoshenko on the continuous foundation: 11 % at 50 Hz (shear deflection "
                   "over the track's 3.5 m bending wavelength), most at 1500 Hz"};

  const cf::Foundation winkler = per_metre(exported_track("static-deflection", "track_smeared.toml"));
  const double s = 1.0 / (1.0 / winkler.pad_stiffness + 1.0 / winkler.ballast_stiffness);
  const double boef = cf::euler_bernoulli_static_receptance(euler.EI, s);
  p["static-deflection/smeared_static_receptance_m_per_N"] = {
      boef, 0.01 * boef, "Euler-Bernoulli beam on Winkler foundation, beta/2s: no shear deflection, 11 % below "
                         "Timoshenko's; 0.075 m supports vs continuous < 1 % (the bench's allowance)"};

  const track::TrackOptions p2_track = exported_track("p2-resonance", "track.toml");
  const double p2 = cf::p2_resonance_Hz(euler_periodic(euler, p2_track, 0.5 * p2_track.sleeper_spacing_m), 687.5, 20.0, 150.0);
  p["p2-resonance/p2_mid_span_Hz"] = {
      p2, 0.01 * p2, "P2 on the Euler-Bernoulli rail on periodic supports: the stiffer rail raises it 4 % on the "
                     "continuous foundation, the discrete supports lower it; ring and damping form < 1 %"};
  return p;
}


}  // namespace

BOOST_AUTO_TEST_SUITE(verdicts)

BOOST_AUTO_TEST_CASE(the_span_frequencies_in_closed_form) {
  // Why pinned-pinned must fail: the Euler-Bernoulli span is 33 % above the Timoshenko span that the
  // bench's reference is, against 0.5 % allowed.
  const double d = exported_track("pinned-pinned", "track.toml").sleeper_spacing_m;
  const cf::Beam rail = timoshenko_rail();
  const double f_e = euler_span_Hz(rail, d), f_t = timoshenko_span_Hz(rail, d);
  BOOST_TEST_MESSAGE("simply supported 0.6 m span: Euler-Bernoulli " << f_e << " Hz, Timoshenko " << f_t << " Hz");
  BOOST_TEST(f_e / f_t > 1.3);
  // The limit the predictions use is Euler-Bernoulli: the same span frequency to 1e-6.
  BOOST_TEST(timoshenko_span_Hz(euler_limit(rail), d) == f_e, boost::test_tools::tolerance(1e-6));
  // And the bench's reference is the Timoshenko span.
  const nlohmann::json* pp = case_of(round_trip().results, "verification/track/pinned-pinned");
  BOOST_REQUIRE(pp != nullptr);
  BOOST_TEST((*pp)["checks"][0]["quantity"] == "rigid_support_pinned_pinned_Hz");
  BOOST_TEST((*pp)["checks"][0]["reference"].get<double>() == f_t, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(the_code_runs_the_cases_it_can_and_says_which_it_cannot) {
  const Round& r = round_trip();
  BOOST_REQUIRE(r.export_rc == 0);
  BOOST_TEST(r.code_rc == 0, text_of(scratch("independent.log")));
  const std::string log = text_of(scratch("independent.log"));
  for (const char* c : {"continuous-limit", "p2-resonance", "pinned-pinned", "static-deflection"})
    BOOST_TEST(has(log, std::string("ran: verification/track/") + c), log);
  BOOST_TEST(has(log, "not run: verification/track/modal-truncation: receptance.csv asks for 'mid_span_lateral_real_m_per_N'"), log);
  BOOST_TEST(!std::filesystem::exists(r.exported / "verification/track/modal-truncation/receptance.csv"));
  BOOST_TEST(has(text_of(r.exported / "manifest.toml"), "code = \"railvv_independent_track\""));
}

BOOST_AUTO_TEST_CASE(every_verdict_is_the_one_physics_predicts) {
  const Round& r = round_trip();
  BOOST_REQUIRE(r.results.is_object());
  BOOST_TEST(r.bench_rc == 1, text_of(scratch("bench.log")));  // some checks fail, none is an error
  BOOST_TEST(r.results["system_under_test"]["code"] == "railvv_independent_track");
  BOOST_TEST(r.results["not_applicable_to_external_results"] == nlohmann::json({"verification/track/sleeper-passing"}));
  const std::map<std::string, Prediction> predicted = predictions();
  std::size_t judged = 0;
  for (const auto& c : r.results["cases"]) {
    const std::string id = c["id"];
    for (const auto& k : c["checks"]) {
      const std::string name = id.substr(std::string("verification/track/").size()) + "/" + k["quantity"].get<std::string>();
      const auto it = predicted.find(name);
      BOOST_REQUIRE_MESSAGE(it != predicted.end(), "no prediction for " << name);
      const Prediction& p = it->second;
      const double measured = k["measured"], reference = k["reference"], allowed = k["allowed"];
      const double miss = std::abs(p.value - reference);
      BOOST_TEST_MESSAGE(name << ": measured " << measured << ", predicted " << p.value << " +- " << p.uncertainty
                              << ", reference " << reference << " +- " << allowed << ": " << k["status"] << " (" << p.why << ")");
      BOOST_TEST(std::abs(measured - p.value) <= p.uncertainty, name << ": the code is not the Euler-Bernoulli theory");
      const bool fails = miss - p.uncertainty > allowed, passes = miss + p.uncertainty < allowed;
      BOOST_TEST((fails || passes), name << ": physics does not decide the verdict");
      if (fails || passes) BOOST_TEST(k["status"] == (fails ? "FAIL" : "PASS"), name);
      ++judged;
    }
  }
  BOOST_TEST(judged == 7u);  // pinned-pinned 4, continuous-limit, static-deflection and p2-resonance 1 each
}

BOOST_AUTO_TEST_CASE(the_code_is_euler_bernoulli_on_the_continuous_foundation_curve) {
  // The continuous limit fails against Timoshenko only by the rail theory: against the Euler-Bernoulli
  // rail on the same continuous foundation the code's smeared track stays within the 2 % the bench
  // allows for 0.075 m supports and a 42 m ring, at every frequency of the grid.
  const std::filesystem::path cl = round_trip().exported / "verification/track/continuous-limit";
  const cf::Foundation f = per_metre(exported_track("continuous-limit", "track_smeared_undamped.toml"));
  const cf::Beam euler_rail = euler_limit(timoshenko_rail());
  std::ifstream in(cl / "receptance.csv");
  std::string line;
  BOOST_REQUIRE(std::getline(in, line));
  BOOST_TEST(line == "f_Hz,mid_span_vertical_real_m_per_N,mid_span_vertical_imag_m_per_N");
  double worst = 0.0;
  int rows = 0;
  while (std::getline(in, line)) {
    double f_Hz = 0.0, re = 0.0, im = 0.0;
    BOOST_REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &f_Hz, &re, &im) == 3);
    const cd euler = continuous_receptance(euler_rail, f, f_Hz);
    worst = std::max(worst, std::abs(cd(re, im) - euler) / std::abs(euler));
    ++rows;
  }
  BOOST_TEST(rows == 300);
  BOOST_TEST_MESSAGE("smeared code vs Euler-Bernoulli rail on the continuous foundation: worst " << worst);
  BOOST_TEST(worst < 0.02);
}

BOOST_AUTO_TEST_CASE(a_deck_key_the_code_does_not_know_is_an_error_naming_it) {
  const std::filesystem::path bad = scratch("bad");
  std::filesystem::create_directories(bad);
  std::filesystem::copy(round_trip().exported / "verification/track/p2-resonance", bad / "p2",
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  std::string deck = text_of(bad / "p2/track.toml");
  deck.replace(deck.find("[track]\n"), 8, "[track]\ncurve_radius_m = 500\n");
  std::ofstream(bad / "p2/track.toml") << deck;
  BOOST_TEST(run(independent_track() + " " + bad.string(), "bad.log") == 2);
  const std::string log = text_of(scratch("bad.log"));
  BOOST_TEST(has(log, "track.toml: line 3: unknown [track] key 'curve_radius_m'"), log);
}

BOOST_AUTO_TEST_SUITE_END()
