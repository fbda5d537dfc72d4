// Another code's results on the bench (docs/external-results.md): the strict readers of results
// files and the manifest, the writer railvv's own results go through, the exported track deck, and
// the round trip through the binary: `railvv export --railvv-results`, then `railvv bench
// --results` gives the ordinary bench's verdicts and measured values and code-to-code agreement with
// railvv everywhere; a receptance shifted 5 % in frequency fails exactly the checks whose tolerance
// that exceeds and differs from railvv on exactly the quantities moved, the verdicts staying those of
// the ordinary checks; a missing file is exit 2. The same round on the wheelset's free-free cylinder
// on Hertz's solutions and on the creep forces, each with a perturbation that fails exactly what its
// tolerances say.
#define BOOST_TEST_MODULE external_results
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"
#include "tests/results_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/code_to_code.hpp"
#include "bench/external_results.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/track_deck.hpp"
#include "model/deck/track_deck_writer.hpp"
#include "model/io/input_error.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track.hpp"

namespace {

using railvv::test::case_of;
using railvv::test::results_of;

using namespace railvv;
using harness::ResultsColumn;
using harness::ResultsFile;
using harness::ResultsGrid;

constexpr char kModule[] = "external_results";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

std::filesystem::path scratch(const std::string& name) { return test::scratch_dir(kModule) / name; }

// A receptance file as continuous-limit asks for it: 50-1500 Hz, 300 log points.
ResultsFile receptance_spec() {
  return {"receptance.csv",
          "track.toml",
          "a row per frequency",
          {{"f", "Hz", "Hz", "frequency"},
           {"a_real", "m_per_N", "m/N", "real part"},
           {"a_imag", "m_per_N", "m/N", "imaginary part"}},
          ResultsGrid{ResultsGrid::Spacing::logarithmic, 50.0, 1500.0, 300}};
}

std::string exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

// The spec's grid with `cell(row, column)` overriding cells ("" keeps the number), as CSV text.
std::string receptance_text(const std::vector<double>& f, const std::string& header = "f_Hz,a_real_m_per_N,a_imag_m_per_N",
                            const std::map<std::pair<int, int>, std::string>& cells = {}) {
  std::ostringstream s;
  s << "# a comment line\n" << header << "\n" << std::setprecision(17);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v[3] = {f[i], 1e-9 / (1.0 + i), -2e-10 * i};
    for (int c = 0; c < 3; ++c) {
      const auto o = cells.find({static_cast<int>(i) + 1, c});
      s << (c ? "," : "") << (o != cells.end() ? o->second : exact(v[c]));
    }
    s << "\n";
  }
  return s.str();
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const std::filesystem::path p = scratch(name);
  std::ofstream(p) << text;
  return p;
}

// The message of the InputError reading `text` gives, "" when it reads.
std::string read_error(const std::string& name, const std::string& text, const ResultsFile& spec = receptance_spec()) {
  const std::filesystem::path p = write(name, text);
  return test::error_of<InputError>([&] { harness::read_results_file(p, spec); });
}

bool has(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

// "case: quantity" of each code-to-code comparison of the report that does not agree, in case order.
std::vector<std::string> differing_of(const nlohmann::json& results) {
  std::vector<std::string> out;
  for (const auto& c : results["cases"]) {
    for (const auto& k : c["code_to_code"]) {
      if (k["agreement"] != "agrees") out.push_back(c["id"].get<std::string>() + ": " + k["quantity"].get<std::string>());
    }
  }
  return out;
}

// The code-to-code tolerance the report shows for one quantity of a case.
const nlohmann::json& code_to_code_of(const nlohmann::json& c, const std::string& quantity) {
  for (const auto& k : c["code_to_code"])
    if (k["quantity"] == quantity) return k;
  throw std::logic_error("no code-to-code comparison " + quantity);
}

int run_railvv(const std::string& args, const std::string& log) {
  const std::string command = test::railvv_binary() + " " + args + " > " + scratch(log).string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}



}  // namespace

BOOST_AUTO_TEST_SUITE(readers)

BOOST_AUTO_TEST_CASE(a_valid_file_reads_back_the_values_written) {
  const ResultsFile spec = receptance_spec();
  harness::ResultsTable t;
  const std::vector<double> f = spec.grid->values();
  std::vector<double> re(f.size()), im(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) re[i] = 1.0 / (3.0 + i), im[i] = -1e-300 * i;
  t.add_column("f_Hz", f);
  t.add_column("a_real_m_per_N", re);
  t.add_column("a_imag_m_per_N", im);
  harness::ResultsRequest request;
  request.files = {spec};
  harness::write_results(scratch("written"), request, {{spec.name, t}});
  const harness::ResultTables back = harness::read_results(scratch("written"), request);
  const harness::ResultsTable& b = back.at(spec.name);
  BOOST_TEST(b.column("f_Hz") == f, boost::test_tools::per_element());
  BOOST_TEST(b.column("a_real_m_per_N") == re, boost::test_tools::per_element());
  BOOST_TEST(b.column("a_imag_m_per_N") == im, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(columns_in_another_order_and_extra_columns_read) {
  std::ostringstream text;
  text << "extra_1,a_imag_m_per_N,f_Hz,a_real_m_per_N\n" << std::setprecision(17);
  for (double f : receptance_spec().grid->values()) text << "7,-1e-10," << f << ",2e-9\n";
  BOOST_TEST(read_error("order.csv", text.str()) == "");
  const harness::ResultsTable t = harness::read_results_file(scratch("order.csv"), receptance_spec());
  BOOST_TEST(t.column("a_imag_m_per_N").front() == -1e-10);
  BOOST_TEST(t.column("f_Hz").back() == 1500.0);
}

BOOST_AUTO_TEST_CASE(a_missing_file_names_it_and_what_it_holds) {
  const std::string m = test::error_of<InputError>([] { harness::read_results_file(scratch("absent.csv"), receptance_spec()); });
  BOOST_TEST(has(m, "absent.csv"));
  BOOST_TEST(has(m, "missing"));
  BOOST_TEST(has(m, "track.toml"));
}

BOOST_AUTO_TEST_CASE(a_missing_column_is_named_with_its_unit) {
  const std::vector<double> f = receptance_spec().grid->values();
  const std::string m = read_error("no_imag.csv", receptance_text(f, "f_Hz,a_real_m_per_N,b_imag_m_per_N"));
  BOOST_TEST(has(m, "line 2, header"));
  BOOST_TEST(has(m, "missing column 'a_imag_m_per_N' (m/N"));
}

BOOST_AUTO_TEST_CASE(a_header_with_other_units_is_named_as_such) {
  const std::vector<double> f = receptance_spec().grid->values();
  const std::string m = read_error("kHz.csv", receptance_text(f, "f_kHz,a_real_m_per_N,a_imag_m_per_N"));
  BOOST_TEST(has(m, "kHz.csv: line 2, column 'f_kHz'"));
  BOOST_TEST(has(m, "other units than the case needs: 'f_Hz' (Hz"));
}

BOOST_AUTO_TEST_CASE(nan_and_inf_are_named_by_row_and_column) {
  const std::vector<double> f = receptance_spec().grid->values();
  for (const std::string bad : {"nan", "NaN", "inf", "-Inf", "1e999"}) {
    const std::string m = read_error("nan.csv", receptance_text(f, "f_Hz,a_real_m_per_N,a_imag_m_per_N", {{{5, 1}, bad}}));
    BOOST_TEST(has(m, "nan.csv: line 7 (data row 5), column 'a_real_m_per_N'"), m);
    BOOST_TEST(has(m, "not finite"), m);
  }
  const std::string m = read_error("text.csv", receptance_text(f, "f_Hz,a_real_m_per_N,a_imag_m_per_N", {{{3, 2}, "0.1x"}}));
  BOOST_TEST(has(m, "line 5 (data row 3), column 'a_imag_m_per_N': expected a number in m/N, got \"0.1x\""), m);
}

BOOST_AUTO_TEST_CASE(a_frequency_that_does_not_increase_is_named) {
  std::vector<double> f = receptance_spec().grid->values();
  f[9] = f[8];
  const std::string m = read_error("flat.csv", receptance_text(f));
  BOOST_TEST(has(m, "line 12 (data row 10), column 'f_Hz'"), m);
  BOOST_TEST(has(m, "does not increase"), m);
}

BOOST_AUTO_TEST_CASE(a_grid_too_short_or_too_coarse_is_named_with_what_the_case_needs) {
  const ResultsGrid short_grid{ResultsGrid::Spacing::logarithmic, 50.0, 1000.0, 300};
  const std::string s = read_error("short.csv", receptance_text(short_grid.values()));
  BOOST_TEST(has(s, "line 302 (data row 300), column 'f_Hz'"), s);
  BOOST_TEST(has(s, "the grid ends at 1000 Hz: too short, the case needs 50 to 1500 Hz"), s);
  const ResultsGrid late{ResultsGrid::Spacing::logarithmic, 60.0, 1500.0, 300};
  BOOST_TEST(has(read_error("late.csv", receptance_text(late.values())), "the grid starts at 60 Hz: too short"));
  const ResultsGrid coarse{ResultsGrid::Spacing::logarithmic, 50.0, 1500.0, 100};
  const std::string c = read_error("coarse.csv", receptance_text(coarse.values()));
  BOOST_TEST(has(c, "line 4 (data row 2), column 'f_Hz'"), c);
  BOOST_TEST(has(c, "too coarse: the case needs a ratio of neighbours <= 1.011"), c);
  // Wider and finer than asked is fine; the checks read the rows within the range.
  const ResultsGrid wider{ResultsGrid::Spacing::logarithmic, 10.0, 3000.0, 800};
  BOOST_TEST(read_error("wider.csv", receptance_text(wider.values())) == "");
}

BOOST_AUTO_TEST_CASE(a_one_row_file_needs_exactly_one_row) {
  const ResultsFile spec{"peaks.csv", "track.toml", "one row", {{"mid_span_peak", "Hz", "Hz", "a peak"}}};
  BOOST_TEST(read_error("one.csv", "mid_span_peak_Hz\n1067.1\n", spec) == "");
  BOOST_TEST(has(read_error("two.csv", "mid_span_peak_Hz\n1067.1\n1068\n", spec), "two.csv: line 3 (data row 2): a second data row"));
  BOOST_TEST(has(read_error("none.csv", "mid_span_peak_Hz\n# no value\n", spec), "no data rows"));
  BOOST_TEST(has(read_error("cells.csv", "mid_span_peak_Hz,x\n1067.1\n", spec), "line 2 (data row 1): 1 cells; the header has 2"));
}

BOOST_AUTO_TEST_CASE(a_file_that_must_repeat_another_grid_does) {
  ResultsFile a = receptance_spec(), b = receptance_spec();
  b.name = "refined.csv";
  b.grid_of = a.name;
  harness::ResultsRequest request;
  request.files = {a, b};
  std::filesystem::create_directories(scratch("grids"));
  std::ofstream(scratch("grids") / a.name) << receptance_text(a.grid->values());
  std::vector<double> other = a.grid->values();
  other[4] *= 1.0 + 1e-12;  // the same grid to the reader's resolution, not row by row
  std::ofstream(scratch("grids") / b.name) << receptance_text(other);
  const std::string m = test::error_of<InputError>([&] { harness::read_results(scratch("grids"), request); });
  BOOST_TEST(has(m, "refined.csv: data row 5, column 'f_Hz': the case needs the grid of receptance.csv row by row"), m);
}

// railvv's columns on the requested grid, the other code's on a grid four times as fine; both
// linear in f, so that interpolating the finer one is exact to rounding.
harness::ResultsTable linear_table(const std::vector<double>& f, double imag_offset_m_per_N) {
  harness::ResultsTable t;
  std::vector<double> re, im;
  for (double x : f) {
    re.push_back(1e-9 * (2.0 - x / 1500.0));
    im.push_back(1e-10 * (x / 1500.0 - 0.5) + imag_offset_m_per_N);  // crosses zero at 750 Hz
  }
  t.add_column("f_Hz", f);
  t.add_column("a_real_m_per_N", re);
  t.add_column("a_imag_m_per_N", im);
  return t;
}

BOOST_AUTO_TEST_CASE(code_to_code_compares_at_railvv_grid_points_against_the_largest_value) {
  ResultsFile spec = receptance_spec();
  harness::ResultsRequest request;
  request.files = {spec};
  const std::vector<double> ours = spec.grid->values();
  const std::vector<double> finer = ResultsGrid{ResultsGrid::Spacing::logarithmic, 40.0, 1600.0, 1200}.values();
  const harness::ResultTables railvv{{spec.name, linear_table(ours, 0.0)}};
  // A column without a declared tolerance is the case's error, not a silent pass.
  BOOST_CHECK_THROW(harness::compare_codes(request, railvv, railvv), std::logic_error);
  for (std::size_t i = 1; i < spec.columns.size(); ++i) spec.columns[i].code_to_code = {0.02, 0.0, "two codes"};
  request.files = {spec};
  const auto same = harness::compare_codes(request, {{spec.name, linear_table(finer, 0.0)}}, railvv);
  BOOST_REQUIRE(same.size() == 2u);  // the grid's column is the abscissa, not compared
  for (const auto& k : same) {
    BOOST_TEST(std::string(harness::agreement_text(k)) == "agrees", k.quantity);
    BOOST_TEST(std::abs(k.deviation) < 1e-12 * k.allowed, k.quantity);
  }
  // The imaginary part 3 % of its largest |value| (0.5e-10 m/N, at 1500 Hz) off everywhere: it
  // differs against 2 % of that, the real part agrees.
  const auto moved = harness::compare_codes(request, {{spec.name, linear_table(finer, 0.03 * 0.5e-10)}}, railvv);
  BOOST_TEST(moved[0].quantity == "receptance.csv/a_real_m_per_N");
  BOOST_TEST(std::string(harness::agreement_text(moved[0])) == "agrees");
  BOOST_TEST(moved[1].quantity == "receptance.csv/a_imag_m_per_N");
  BOOST_TEST(std::string(harness::agreement_text(moved[1])) == "differs");
  BOOST_TEST(moved[1].allowed == 0.02 * 0.5e-10, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(moved[1].deviation == 0.03 * 0.5e-10, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(the_manifest_is_strict) {
  std::filesystem::create_directories(scratch("manifest"));
  BOOST_TEST(has(test::error_of<InputError>([] { harness::read_manifest(scratch("manifest")); }), "manifest.toml: missing"));
  std::ofstream(scratch("manifest") / "manifest.toml") << "code = \"X\"\nversion = \"1\"\n";
  BOOST_TEST(has(test::error_of<InputError>([] { harness::read_manifest(scratch("manifest")); }), "'run_by': required"));
  std::ofstream(scratch("manifest") / "manifest.toml") << "code = \"X\"\nversion = \"1\"\nrun_by = \"me\"\nauthor = \"me\"\n";
  BOOST_TEST(has(test::error_of<InputError>([] { harness::read_manifest(scratch("manifest")); }), "unknown key 'author'"));
  harness::write_manifest(scratch("manifest"), {"My \"code\"", "2.0", "A. Engineer", "notes", {}});
  const harness::SystemUnderTest s = harness::read_manifest(scratch("manifest"));
  BOOST_TEST(s.code == "My \"code\"");
  BOOST_TEST(s.run_by == "A. Engineer");
}

BOOST_AUTO_TEST_CASE(the_exported_track_deck_reads_back_every_value) {
  // Every value off its default, so that a key the writer left out would read back as the default.
  track::TrackOptions o;
  o.rail_file = test::builtin_rail_file();
  o.sleeper_spacing_m = 0.61;
  o.sleepers = 71;
  o.sleeper_mass_kg = 300.1;
  o.sleeper_roll_inertia_kg_m2 = 170.3;
  o.pad_stiffness_N_per_m = 1.1e9 / 3.0;
  o.pad_damping_Ns_per_m = 51e3;
  o.ballast_stiffness_N_per_m = 2.1e8;
  o.ballast_damping_Ns_per_m = 1.51e5;
  o.table1_values = track::Table1Values::per_sleeper;
  o.max_frequency_Hz = 7000.5;
  o.rail_modal_damping = 0.011;
  o.residual_flexibility = false;
  o.rail_half_distance_m = 0.7505;
  o.lateral = {3.7e8, 5.1e4, 5.4e7, 8.6e4, 1.8e6, 93.1};
  std::filesystem::copy_file(o.rail_file, scratch("rail.csv"), std::filesystem::copy_options::overwrite_existing);
  const std::string text = deck::track_deck_text(o, "rail.csv");
  std::ofstream(scratch("track.toml")) << text;
  const track::TrackOptions r = deck::read_track(deck::Deck::load(scratch("track.toml")).root());
  BOOST_TEST(r.rail_file == scratch("rail.csv"));
  BOOST_TEST(deck::track_deck_text(r, "rail.csv") == text);
  BOOST_TEST(r.pad_stiffness_N_per_m == o.pad_stiffness_N_per_m);  // exact, not to printed digits
  BOOST_TEST(r.lateral.pad_roll_damping_Nms_per_rad == o.lateral.pad_roll_damping_Nms_per_rad);
  BOOST_TEST((r.table1_values == o.table1_values && r.residual_flexibility == o.residual_flexibility));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(round_trip)

// The round trip, a perturbed result and an unreadable one, through the binary, on the track's
// frequency-domain cases (the quick ones that take external results).
BOOST_AUTO_TEST_CASE(railvv_results_judged_as_external_give_the_ordinary_bench) {
  const std::string cases = "'verification/track/*'";
  const std::filesystem::path exported = scratch("exported"), ordinary = scratch("ordinary"), judged = scratch("judged");
  BOOST_REQUIRE(run_railvv("export " + cases + " --out " + exported.string() + " --railvv-results", "export.log") == 0);
  const std::string export_log = text_of(scratch("export.log"));
  BOOST_TEST(has(export_log, "not applicable to external results: verification/track/free-rail-modes"), export_log);
  BOOST_TEST(has(export_log, "not applicable to external results: verification/track/sleeper-passing"), export_log);
  const std::filesystem::path pp = exported / "verification/track/pinned-pinned";
  for (const char* f : {"track.toml", "track_rigid.toml", "request.json", "REQUEST.md", "track_peaks.csv", "track_rigid_peaks.csv"})
    BOOST_TEST(std::filesystem::is_regular_file(pp / f), f);
  BOOST_TEST(has(text_of(pp / "track_rigid.toml"), "pad_stiffness_N_per_m = 1e+13"));

  BOOST_REQUIRE(run_railvv("bench --quick --no-figures --jobs 2 --only " + cases + " --report " + ordinary.string(), "ordinary.log") == 0);
  const int rc = run_railvv("bench --quick --no-figures --jobs 2 --only " + cases + " --results " + exported.string() +
                                " --report " + judged.string(), "judged.log");
  BOOST_TEST(rc == 0, text_of(scratch("judged.log")));
  const nlohmann::json a = results_of(ordinary), b = results_of(judged);
  BOOST_TEST(b["system_under_test"]["code"] == "railvv");
  BOOST_TEST(b["not_applicable_to_external_results"] ==
             nlohmann::json({"verification/track/free-rail-modes", "verification/track/sleeper-passing"}));
  BOOST_TEST(has(text_of(judged / "summary.md"), "System under test: railvv"));
  BOOST_TEST(has(text_of(judged / "index.html"), "System under test:"));
  BOOST_TEST(b["cases"].size() == 5u);
  for (const auto& c : b["cases"]) {
    const nlohmann::json* o = case_of(a, c["id"]);
    BOOST_REQUIRE(o != nullptr);
    BOOST_TEST(c["status"] == (*o)["status"], c["id"]);
    BOOST_REQUIRE(c["checks"].size() == (*o)["checks"].size());
    for (std::size_t i = 0; i < c["checks"].size(); ++i) {
      BOOST_TEST(c["checks"][i]["quantity"] == (*o)["checks"][i]["quantity"]);
      BOOST_TEST(c["checks"][i]["measured"].get<double>() == (*o)["checks"][i]["measured"].get<double>(),
                 c["id"] << " " << c["checks"][i]["quantity"]);  // exactly: the same doubles
      BOOST_TEST(c["checks"][i]["status"] == (*o)["checks"][i]["status"]);
    }
    // railvv against itself: every requested column but a grid's compared, and equal.
    BOOST_TEST(!c["code_to_code"].empty(), c["id"]);
    for (const auto& k : c["code_to_code"]) {
      BOOST_TEST(k["kind"] == "code_to_code");
      BOOST_TEST(k["agreement"] == "agrees", c["id"] << " " << k["quantity"]);
      BOOST_TEST(k["deviation"].get<double>() == 0.0, c["id"] << " " << k["quantity"]);
      BOOST_TEST(!k["rationale"].get<std::string>().empty());
    }
    BOOST_TEST(!o->contains("code_to_code"), c["id"]);  // an ordinary bench shows none
  }
  BOOST_TEST(!a.contains("code_to_code"));
  // 3 located frequencies, 2 + 2 x 8 receptance columns, 3 static receptances, 2 P2 frequencies.
  BOOST_TEST(b["code_to_code"]["compared"] == 26);
  BOOST_TEST(b["code_to_code"]["differing"].empty());
  BOOST_TEST(has(text_of(judged / "summary.md"), "## Code-to-code comparison with railvv"));
  BOOST_TEST(has(text_of(judged / "summary.md"), "26 of 26 quantities agree"));
  BOOST_TEST(has(text_of(scratch("judged.log")), "code to code: 26 of 26 quantities agree with railvv"));

  // Perturbed: the continuous-limit receptance 5 % higher in frequency, alpha'(f) = alpha(f / 1.05),
  // computed on the exported deck; the pinned-pinned frequencies 5 % higher.
  const std::filesystem::path perturbed = scratch("perturbed");
  std::filesystem::copy(exported, perturbed, std::filesystem::copy_options::recursive);
  const std::filesystem::path cl = perturbed / "verification/track/continuous-limit";
  const track::Track smeared =
      track::Track::build(deck::read_track(deck::Deck::load(cl / "track_smeared_undamped.toml").root()), track::Curve{});
  track::ReceptanceOptions shifted;
  shifted.f_min_Hz = 50.0 / 1.05;
  shifted.f_max_Hz = 1500.0 / 1.05;
  shifted.points = 300;
  const auto rows = track::receptance_curve(smeared, shifted);
  track::ReceptanceOptions unshifted = shifted;
  unshifted.f_min_Hz = 50.0;
  unshifted.f_max_Hz = 1500.0;
  const auto unshifted_rows = track::receptance_curve(smeared, unshifted);
  {
    std::ofstream out(cl / "receptance.csv");
    out << "f_Hz,mid_span_vertical_real_m_per_N,mid_span_vertical_imag_m_per_N\n" << std::setprecision(17);
    const std::vector<double> f = ResultsGrid{ResultsGrid::Spacing::logarithmic, 50.0, 1500.0, 300}.values();
    for (std::size_t i = 0; i < f.size(); ++i)
      out << f[i] << "," << rows[i].receptance_m_per_N.real() << "," << rows[i].receptance_m_per_N.imag() << "\n";
  }
  const nlohmann::json* pinned = case_of(b, "verification/track/pinned-pinned");
  auto scaled = [&](const std::string& quantity) {
    for (const auto& k : (*pinned)["checks"])
      if (k["quantity"] == quantity) return 1.05 * k["measured"].get<double>();
    throw std::logic_error("no check " + quantity);
  };
  const std::filesystem::path perturbed_pp = perturbed / "verification/track/pinned-pinned";
  std::ofstream(perturbed_pp / "track_rigid_peaks.csv")
      << std::setprecision(17) << "mid_span_peak_Hz\n" << scaled("rigid_support_pinned_pinned_Hz") << "\n";
  std::ofstream(perturbed_pp / "track_peaks.csv")
      << std::setprecision(17) << "mid_span_peak_Hz,over_sleeper_antiresonance_Hz\n"
      << scaled("table1_mid_span_peak_Hz") << "," << scaled("table1_over_sleeper_antiresonance_Hz") << "\n";
  BOOST_TEST(run_railvv("bench --quick --no-figures --jobs 2 --only " + cases + " --results " + perturbed.string() +
                            " --report " + scratch("perturbed-report").string(), "perturbed.log") == 1);
  const nlohmann::json p = results_of(scratch("perturbed-report"));
  for (const auto& c : p["cases"]) {
    const nlohmann::json& before = *case_of(b, c["id"]);
    for (std::size_t i = 0; i < c["checks"].size(); ++i) {
      const auto& k = c["checks"][i];
      std::string expected = before["checks"][i]["status"];
      if (c["id"] == "verification/track/continuous-limit") expected = "FAIL";  // a resonant curve moved 5 %
      if (c["id"] == "verification/track/pinned-pinned") {
        const double moved = std::abs(1.05 * before["checks"][i]["measured"].get<double>() - k["reference"].get<double>());
        expected = moved > k["allowed"].get<double>() ? "FAIL" : "PASS";
      }
      BOOST_TEST_MESSAGE("perturbed: " << c["id"] << " " << k["quantity"] << " = " << k["measured"] << " against "
                                        << k["reference"] << ": " << k["status"]);
      BOOST_TEST(k["status"] == expected, c["id"] << " " << k["quantity"]);
    }
    // The code-to-code comparison is no verdict: the status is the ordinary checks'.
    const bool all_pass = std::all_of(c["checks"].begin(), c["checks"].end(), [](const auto& k) { return k["status"] == "PASS"; });
    BOOST_TEST(c["status"] == (all_pass ? "PASS" : "FAIL"), c["id"]);
  }
  // Code to code, derived from the declared tolerances: the pinned-pinned frequencies moved 5 %
  // against their relative tolerance; each part of the shifted receptance by its largest change on
  // the grid against the tolerance times the part's largest |value|. Nothing else moved.
  std::vector<std::string> expected_differing;
  const nlohmann::json& pinned_p = *case_of(p, "verification/track/pinned-pinned");
  for (const char* q : {"track_rigid_peaks.csv/mid_span_peak_Hz", "track_peaks.csv/mid_span_peak_Hz",
                        "track_peaks.csv/over_sleeper_antiresonance_Hz"}) {
    if (0.05 > code_to_code_of(pinned_p, q)["rel_tol"].get<double>()) expected_differing.push_back("verification/track/pinned-pinned: " + std::string(q));
  }
  const nlohmann::json& cl_p = *case_of(p, "verification/track/continuous-limit");
  for (const bool real : {true, false}) {
    const std::string q = std::string("receptance.csv/mid_span_vertical_") + (real ? "real" : "imag") + "_m_per_N";
    auto part = [real](const auto& row) { return real ? row.receptance_m_per_N.real() : row.receptance_m_per_N.imag(); };
    double change = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      change = std::max(change, std::abs(part(rows[i]) - part(unshifted_rows[i])));
      scale = std::max(scale, std::abs(part(unshifted_rows[i])));
    }
    const double rel_tol = 0.02;  // kReceptanceCurve of verification/track_cases.cpp, shown as abs_tol = rel_tol x scale
    BOOST_TEST(code_to_code_of(cl_p, q)["abs_tol"].get<double>() == rel_tol * scale, boost::test_tools::tolerance(1e-3));
    BOOST_TEST_MESSAGE("perturbed code to code: " << q << " changes by " << change / scale << " of its largest |value|");
    if (change > rel_tol * scale) expected_differing.push_back("verification/track/continuous-limit: " + q);
  }
  BOOST_TEST(differing_of(p) == expected_differing, boost::test_tools::per_element());
  BOOST_TEST(expected_differing.size() == 5u);  // the perturbation is far outside every tolerance it meets
  BOOST_TEST(p["code_to_code"]["differing"] == nlohmann::json(expected_differing));
  for (const std::string& q : expected_differing) BOOST_TEST(has(text_of(scratch("perturbed-report") / "summary.md"), q), q);

  // Unreadable: a missing results file stops the bench with exit 2, naming it.
  std::filesystem::remove(cl / "receptance.csv");
  BOOST_TEST(run_railvv("bench --quick --no-figures --only " + cases + " --results " + perturbed.string() + " --report " +
                            scratch("missing-report").string(), "missing.log") == 2);
  BOOST_TEST(has(text_of(scratch("missing.log")), "continuous-limit/receptance.csv: missing"), text_of(scratch("missing.log")));
}

// One case's round: exported with railvv's results and judged as external, which gives the ordinary
// bench's verdicts and measured values and code-to-code agreement everywhere; then the one-row
// `file` with the columns `moved` picks scaled by `factor`, judged again.
struct Round {
  nlohmann::json ordinary, judged, perturbed;  // the case's record in each report
};

Round one_case_round(const std::string& id, const std::string& file, const std::function<bool(const std::string&)>& moved,
                     double factor) {
  const std::string stem = harness::slug(id);
  const std::filesystem::path exported = scratch(stem), folder = exported / id;
  BOOST_REQUIRE(run_railvv("export " + id + " --out " + exported.string() + " --railvv-results", stem + "-export.log") == 0);
  BOOST_REQUIRE(run_railvv("bench --quick --no-figures --only " + id + " --report " + scratch(stem + "-ordinary").string(),
                           stem + "-ordinary.log") == 0);
  auto judge = [&](const std::string& report) {
    run_railvv("bench --quick --no-figures --only " + id + " --results " + exported.string() + " --report " +
                   scratch(report).string(), report + ".log");
    return *case_of(results_of(scratch(report)), id);
  };
  Round r{*case_of(results_of(scratch(stem + "-ordinary")), id), judge(stem + "-judged"), {}};
  BOOST_TEST(r.judged["status"] == r.ordinary["status"]);
  BOOST_REQUIRE(r.judged["checks"].size() == r.ordinary["checks"].size());
  for (std::size_t i = 0; i < r.judged["checks"].size(); ++i) {
    const auto &j = r.judged["checks"][i], &o = r.ordinary["checks"][i];
    BOOST_TEST(j["measured"].get<double>() == o["measured"].get<double>(), j["quantity"]);  // the same doubles
    BOOST_TEST(j["status"] == o["status"], j["quantity"]);
  }
  BOOST_TEST(!r.judged["code_to_code"].empty());
  for (const auto& k : r.judged["code_to_code"]) BOOST_TEST(k["agreement"] == "agrees", k["quantity"]);
  // railvv wrote the file as a header and one row.
  std::istringstream text(text_of(folder / file));
  std::string header, row;
  std::getline(text, header);
  std::getline(text, row);
  std::istringstream headers(header), cells(row);
  std::ostringstream out;
  out << header << "\n" << std::setprecision(17);
  const char* separator = "";
  for (std::string h, cell; std::getline(headers, h, ',') && std::getline(cells, cell, ','); separator = ",")
    out << separator << (moved(h) ? factor : 1.0) * std::stod(cell);
  std::ofstream(folder / file) << out.str() << "\n";
  r.perturbed = judge(stem + "-perturbed");
  return r;
}

// The status a perturbed run's case must have: that of its checks, the code-to-code comparison no part of it.
std::string status_of_checks(const nlohmann::json& c) {
  const bool all_pass = std::all_of(c["checks"].begin(), c["checks"].end(), [](const auto& k) { return k["status"] == "PASS"; });
  return all_pass ? "PASS" : "FAIL";
}

// The wheelset's free-free cylinder, its bending frequencies 2 % higher: the checks whose tolerance
// that exceeds fail, and the code-to-code comparison names exactly those columns.
BOOST_AUTO_TEST_CASE(the_cylinder_frequencies_round_trip_and_a_perturbation_fails_what_it_should) {
  const auto bending = [](const std::string& h) { return h.rfind("bending_", 0) == 0; };
  const Round r = one_case_round("verification/wheelset/cylinder", "cylinder_frequencies.csv", bending, 1.02);
  BOOST_TEST(r.judged["code_to_code"].size() == 6u);
  for (const char* f : {"cylinder.toml", "cylinder.csv", "request.json", "REQUEST.md"})
    BOOST_TEST(std::filesystem::is_regular_file(scratch("verification.wheelset.cylinder") / "verification/wheelset/cylinder" / f), f);
  const nlohmann::json& p = r.perturbed;
  for (std::size_t i = 0; i < p["checks"].size(); ++i) {
    const auto& k = p["checks"][i];
    const bool bent = bending(k["quantity"]);
    const double moved = std::abs((bent ? 1.02 : 1.0) * r.ordinary["checks"][i]["measured"].get<double>() - k["reference"].get<double>());
    BOOST_TEST(k["status"] == (moved > k["allowed"].get<double>() ? "FAIL" : "PASS"), k["quantity"]);
    const auto& c = p["code_to_code"][i];  // the request's columns in the checks' order
    BOOST_TEST(c["quantity"] == "cylinder_frequencies.csv/" + k["quantity"].get<std::string>());
    BOOST_TEST(c["agreement"] == ((bent ? 0.02 : 0.0) > c["rel_tol"].get<double>() ? "differs" : "agrees"), c["quantity"]);
  }
  BOOST_TEST(p["status"] == status_of_checks(p));
  BOOST_TEST(p["status"] == "FAIL");  // 2 % is outside the bending checks' 1 %
}

// Hertz's ellipses, every semi-axis ratio 1 % higher: the ratio check (1e-6) fails, the others pass,
// and the code-to-code comparison names exactly the nine ratios.
BOOST_AUTO_TEST_CASE(the_hertz_solutions_round_trip_and_a_perturbation_fails_what_it_should) {
  const auto ratio = [](const std::string& h) { return h.find("_b_over_a_") != std::string::npos; };
  const Round r = one_case_round("verification/contact/hertz", "ellipses.csv", ratio, 1.01);
  BOOST_TEST(r.judged["code_to_code"].size() == 4u + 2u * 9u + 1u);  // circles, 9 ellipses, the worked example
  const nlohmann::json& p = r.perturbed;
  for (std::size_t i = 0; i < p["checks"].size(); ++i) {
    const auto& k = p["checks"][i];
    // The largest |b/a / k' - 1| grows from round-off to 1 %; no other measured value moves.
    const double moved = k["quantity"] == "ellipse_ratio_max_relative_error" ? 0.01 : 0.0;
    const double deviation = std::abs(r.ordinary["checks"][i]["deviation"].get<double>()) + moved;
    BOOST_TEST(k["status"] == (deviation > k["allowed"].get<double>() ? "FAIL" : "PASS"), k["quantity"]);
  }
  for (const auto& c : p["code_to_code"]) {
    const std::string file_header = c["quantity"];
    const bool moved = ratio(file_header.substr(file_header.find('/') + 1));
    BOOST_TEST(c["agreement"] == ((moved ? 0.01 : 0.0) > c["rel_tol"].get<double>() ? "differs" : "agrees"), file_header);
  }
  BOOST_TEST(p["status"] == status_of_checks(p));
  BOOST_TEST(p["status"] == "FAIL");
}

// The creep forces, Shen-Hedrick-Elkins' linear-range forces 1 % larger: the linear-limit checks
// (0.1 %) fail, the saturation and FASTSIM checks, which read other columns, pass, and the
// code-to-code comparison names exactly the two moved columns.
BOOST_AUTO_TEST_CASE(the_creep_forces_round_trip_and_a_perturbation_fails_what_it_should) {
  const auto linear = [](const std::string& h) { return h.rfind("linear_", 0) == 0; };
  const Round r = one_case_round("verification/contact/creep", "she_forces.csv", linear, 1.01);
  BOOST_TEST(r.judged["code_to_code"].size() == 6u + 4u);  // Shen-Hedrick-Elkins', FASTSIM's
  for (const char* f : {"creep.toml", "contact_ellipse.csv", "request.json", "REQUEST.md"})
    BOOST_TEST(std::filesystem::is_regular_file(scratch("verification.contact.creep") / "verification/contact/creep" / f), f);
  const nlohmann::json& p = r.perturbed;
  for (std::size_t i = 0; i < p["checks"].size(); ++i) {
    const auto& k = p["checks"][i];
    // The two linear-limit checks read the moved columns (their measured value is -F); no other moves.
    const bool moved = k["quantity"] == "she_longitudinal_at_1e-6_N" || k["quantity"] == "she_lateral_at_1e-6_N";
    const double measured = (moved ? 1.01 : 1.0) * r.ordinary["checks"][i]["measured"].get<double>();
    BOOST_TEST(k["measured"].get<double>() == measured, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(k["status"] == (std::abs(measured - k["reference"].get<double>()) > k["allowed"].get<double>() ? "FAIL" : "PASS"),
               k["quantity"]);
  }
  for (const auto& c : p["code_to_code"]) {
    const std::string file_header = c["quantity"];
    const bool moved = file_header.rfind("she_forces.csv/", 0) == 0 && linear(file_header.substr(file_header.find('/') + 1));
    BOOST_TEST(c["agreement"] == ((moved ? 0.01 : 0.0) > c["rel_tol"].get<double>() ? "differs" : "agrees"), file_header);
  }
  BOOST_TEST(std::count_if(p["code_to_code"].begin(), p["code_to_code"].end(),
                           [](const auto& c) { return c["agreement"] == "differs"; }) == 2);
  BOOST_TEST(p["status"] == status_of_checks(p));
  BOOST_TEST(p["status"] == "FAIL");  // 1 % is outside the linear limit's 0.1 %
}

BOOST_AUTO_TEST_SUITE_END()
