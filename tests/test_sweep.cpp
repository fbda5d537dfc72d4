// Sweeps: deck overrides, the designs, and `railvv sweep` end to end (threaded against mpirun,
// killed and resumed, bad input).
#define BOOST_TEST_MODULE sweep
#include <boost/test/unit_test.hpp>

#include <boost/random/sobol.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "harness/sweep/sweep_figures.hpp"
#include "uncertainty/design.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace railvv;
using uncertainty::Design;
using uncertainty::Factor;

namespace {

constexpr char kModule[] = "sweep";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

double number_of(const deck::Override::Value& v) { return std::get<double>(v); }

// Runs the binary with `args`; returns its exit status and what it printed on stderr.
std::pair<int, std::string> run_railvv(const std::string& args) {
  const fs::path err = test::scratch_dir(kModule) / "stderr.txt";
  const int rc = std::system((railvv::test::railvv_binary() + " " + args + " >/dev/null 2>" + err.string()).c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str()};
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// points.csv without its wall-time column (the only one that depends on the machine's load).
std::string without_wall_time(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  int wall = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    if (wall < 0) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "wall_s") wall = static_cast<int>(i);
      }
      BOOST_REQUIRE(wall >= 0);
    }
    cells.erase(cells.begin() + wall);
    for (const auto& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

std::size_t lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// A cheap case that reads a deck (written in code): the steady state of a small rigid model.
const std::string kCheapSweep =
    "sweep --case verification/simulation/steady-state-balance --vary run.speed_kmh=100,120,140,160,180 --no-figures";

}  // namespace

BOOST_AUTO_TEST_SUITE(deck_overrides)

BOOST_AUTO_TEST_CASE(an_override_replaces_a_value_and_creates_its_tables) {
  const deck::Deck d = deck::Deck::parse("[run]\nspeed_kmh = 150.0\n", "x.toml",
                                         {{"run.speed_kmh", 100.0, "--vary"}, {"curve.radius_m", 500L, "--vary"}});
  const simulation::Scenario s = deck::read_scenario(d);
  BOOST_TEST(s.run.speed_m_s == 100.0 / 3.6, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(*s.curve.radius_m == 500.0);
}

BOOST_AUTO_TEST_CASE(a_bad_override_is_the_decks_error_naming_the_override) {
  const std::string unknown = test::error_of<deck::DeckError>(
      [] { deck::read_scenario(deck::Deck::parse("", "x.toml", {{"run.no_such_key", 1.0, "--vary"}})); });
  BOOST_TEST(unknown.find("unknown key 'run.no_such_key'") != std::string::npos);
  BOOST_TEST(unknown.find("override run.no_such_key = 1.0 (--vary)") != std::string::npos);
  const std::string type = test::error_of<deck::DeckError>(
      [] { deck::read_scenario(deck::Deck::parse("", "x.toml", {{"wheelset.model", 1.0, "--vary"}})); });
  BOOST_TEST(type.find("wheelset.model") != std::string::npos);
  BOOST_TEST(type.find("expected a string") != std::string::npos);
  const std::string range = test::error_of<deck::DeckError>(
      [] { deck::read_scenario(deck::Deck::parse("", "x.toml", {{"contact.friction", -0.3, "--vary"}})); });
  BOOST_TEST(range.find("contact.friction") != std::string::npos);
  const std::string table = test::error_of<deck::DeckError>(
      [] { deck::Deck::parse("[run]\nspeed_kmh = 1.0\n", "x.toml", {{"run.speed_kmh.x", 1.0, "--vary"}}); });
  BOOST_TEST(table.find("'speed_kmh' is not a table") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(values_from_the_command_line_take_their_toml_type) {
  BOOST_TEST(std::get<long>(deck::Override::parse_value("70")) == 70);
  BOOST_TEST(std::get<double>(deck::Override::parse_value("0.35")) == 0.35);
  BOOST_TEST(std::get<double>(deck::Override::parse_value("1e9")) == 1e9);
  BOOST_TEST(std::get<bool>(deck::Override::parse_value("false")) == false);
  BOOST_TEST(std::get<std::string>(deck::Override::parse_value("rigid")) == "rigid");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sweep_design)

BOOST_AUTO_TEST_CASE(oat_has_the_nominal_point_then_each_key_alone) {
  const std::vector<Factor> f{Factor::parse("excitation.flat_length_m=0.03:0.07"), Factor::parse("run.speed_kmh=100,150,200")};
  const auto points = make_points(f, Design::parse("oat"));
  BOOST_REQUIRE_EQUAL(points.size(), 1u + 5u + 3u);
  BOOST_TEST(points[0].overrides.empty());
  for (std::size_t i = 1; i < points.size(); ++i) {
    BOOST_REQUIRE_EQUAL(points[i].overrides.size(), 1u);
    BOOST_TEST(points[i].index == static_cast<int>(i));
  }
  BOOST_TEST(points[1].overrides[0].key == "excitation.flat_length_m");
  BOOST_TEST(number_of(points[1].overrides[0].value) == 0.03);
  BOOST_TEST(number_of(points[3].overrides[0].value) == 0.05, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(number_of(points[5].overrides[0].value) == 0.07);
  BOOST_TEST(points[6].overrides[0].key == "run.speed_kmh");
  BOOST_TEST(std::get<long>(points[8].overrides[0].value) == 200);
  // A range's own level count wins over the design's.
  BOOST_TEST(make_points({Factor::parse("contact.friction=0.3:0.4:3")}, Design::parse("oat")).size() == 4u);
}

BOOST_AUTO_TEST_CASE(grid_is_the_full_factorial) {
  const std::vector<Factor> f{Factor::parse("a.x=1,2,3"), Factor::parse("a.y=0:1:4"), Factor::parse("a.z=p,q")};
  const auto points = make_points(f, Design::parse("grid"));
  BOOST_REQUIRE_EQUAL(points.size(), 3u * 4u * 2u);
  std::set<std::string> distinct;
  for (const auto& p : points) {
    BOOST_REQUIRE_EQUAL(p.overrides.size(), 3u);
    distinct.insert(p.overrides[0].value_text() + p.overrides[1].value_text() + p.overrides[2].value_text());
  }
  BOOST_TEST(distinct.size() == points.size());
}

BOOST_AUTO_TEST_CASE(lhs_puts_one_point_in_each_stratum_of_each_range) {
  constexpr int n = 16;
  const std::vector<Factor> f{Factor::parse("a.x=2:4"), Factor::parse("a.y=-1:0"), Factor::parse("a.z=10:20")};
  Design d = Design::parse("lhs:16");
  d.seed = 7;
  const auto points = make_points(f, d);
  BOOST_REQUIRE_EQUAL(points.size(), static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < f.size(); ++k) {
    std::vector<int> count(n, 0);
    for (const auto& p : points) {
      const double u = (number_of(p.overrides[k].value) - f[k].range->lo) / (f[k].range->hi - f[k].range->lo);
      BOOST_REQUIRE(u >= 0.0 && u < 1.0);
      ++count[static_cast<int>(u * n)];
    }
    for (int c : count) BOOST_TEST(c == 1);
  }
  // Reproducible with the seed, different with another.
  BOOST_TEST(make_points(f, d)[3].overrides[1].value_text() == points[3].overrides[1].value_text());
  d.seed = 8;
  BOOST_TEST(make_points(f, d)[3].overrides[1].value_text() != points[3].overrides[1].value_text());
}

BOOST_AUTO_TEST_CASE(sobol_points_are_boosts_sequence) {
  const std::vector<Factor> f{Factor::parse("a.x=0:1"), Factor::parse("a.y=10:30")};
  const auto points = make_points(f, Design::parse("sobol:8"));  // from index 1 (the default seed)
  boost::random::sobol reference(2);
  for (const auto& p : points) {
    const double ux = std::ldexp(static_cast<double>(reference()), -64);
    const double uy = std::ldexp(static_cast<double>(reference()), -64);
    BOOST_TEST(number_of(p.overrides[0].value) == ux);
    BOOST_TEST(number_of(p.overrides[1].value) == 10.0 + 20.0 * uy);
  }
  // The first coordinate is the base-2 van der Corput sequence in Gray-code order.
  const double expected[] = {0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125, 0.1875};
  Design later = Design::parse("sobol:2");
  later.seed = 3;
  BOOST_TEST(number_of(make_points(f, later)[0].overrides[0].value) == expected[2]);
  for (int i = 0; i < 8; ++i) BOOST_TEST(number_of(points[i].overrides[0].value) == expected[i]);
}

BOOST_AUTO_TEST_CASE(bad_specs_name_the_argument) {
  using test::error_of;
  using uncertainty::SweepError;
  BOOST_TEST(error_of<SweepError>([] { Factor::parse("run.speed_kmh="); }).find("empty") != std::string::npos);
  BOOST_TEST(error_of<SweepError>([] { Factor::parse("wheelset.model=rigid:flexible"); }).find("takes numbers") !=
             std::string::npos);
  BOOST_TEST(error_of<SweepError>([] { Factor::parse("a.x=2:1"); }).find("lo < hi") != std::string::npos);
  BOOST_TEST(error_of<SweepError>([] { Factor::parse("speed"); }).find("KEY=SPEC") != std::string::npos);
  BOOST_TEST(error_of<SweepError>([] { Design::parse("lhs:0"); }).find("lhs:0") != std::string::npos);
  BOOST_TEST(error_of<SweepError>([] { Design::parse("montecarlo"); }).find("oat, grid") != std::string::npos);
  BOOST_TEST(error_of<SweepError>([] { make_points({Factor::parse("a.x=1"), Factor::parse("a.x=2")}, Design{}); })
                 .find("twice") != std::string::npos);
}

// A design's words are its kind's name in kDesignKindNames (with :N where it takes a count): each
// reads back as written, and an unknown one's message lists every kind in the table's form.
BOOST_AUTO_TEST_CASE(design_words_come_from_the_kind_table) {
  for (const auto& [kind, name] : uncertainty::kDesignKindNames) {
    const std::string text = std::string(name) + (Design::counted(kind) ? ":7" : "");
    const Design d = Design::parse(text);
    BOOST_TEST((d.kind == kind), text);
    BOOST_TEST(d.text() == text);
  }
  const std::string m = test::error_of<uncertainty::SweepError>([] { Design::parse("montecarlo"); });
  BOOST_TEST(m.find("expected oat, grid, lhs:N or sobol:N") != std::string::npos, m);
  BOOST_TEST(test::error_of<uncertainty::SweepError>([] { Design::parse("grid:3"); }).find("takes no point count") !=
             std::string::npos);
}

// An oat sweep's tornado: a horizontal bar per key (its range over the key's points and the
// nominal one), named on the y axis with the key and its values, the largest swing on top, the
// nominal value a vertical line; the bars one colour and one key entry.
BOOST_AUTO_TEST_CASE(the_oat_tornado_puts_the_largest_swing_on_top) {
  harness::sweep::SweepOptions o;
  o.case_id = "verification/t/x";
  o.factors = {Factor::parse("m.b_m=0,0.1"), Factor::parse("m.a_m=0,1")};
  const auto point = [](int index, std::vector<std::string> values, double q) {
    harness::sweep::PointResult r;
    r.index = index;
    r.values = std::move(values);
    r.ok = true;
    r.quantities = {{"q", "N", q}};
    return r;
  };
  const std::vector<harness::sweep::PointResult> results = {
      point(0, {"nominal", "nominal"}, 6.0), point(1, {"0", "nominal"}, 6.0), point(2, {"0.1", "nominal"}, 6.1),
      point(3, {"nominal", "0"}, 1.0), point(4, {"nominal", "1"}, 11.0)};
  const auto figures = harness::sweep::sweep_figures(o, results);
  const auto tornado = std::find_if(figures.begin(), figures.end(), [](const auto& f) { return f.name == "tornado-q"; });
  BOOST_REQUIRE(tornado != figures.end());
  const harness::Figure& f = *tornado;
  BOOST_TEST(f.x_label == "q [N]");
  BOOST_REQUIRE(f.y_ticks.size() == 2u);
  BOOST_REQUIRE(f.bands.size() == 2u);
  BOOST_TEST(f.y_ticks[0].first > f.y_ticks[1].first);
  BOOST_TEST(f.y_ticks[0].second == "m.a_m = " + o.factors[1].spec_text());
  BOOST_TEST(f.y_ticks[1].second == "m.b_m = " + o.factors[0].spec_text());
  BOOST_TEST(f.bands[0].x == (std::vector<double>{1.0, 11.0}), boost::test_tools::per_element());
  BOOST_TEST(f.bands[1].x == (std::vector<double>{6.0, 6.1}), boost::test_tools::per_element());
  for (const harness::Band& bar : f.bands) {
    BOOST_TEST(bar.lower[0] == bar.lower[1]);
    BOOST_TEST(bar.label == f.bands[0].label);
  }
  BOOST_REQUIRE(f.series.size() == 1u);
  BOOST_TEST(f.series[0].label == "nominal");
  BOOST_TEST(f.series[0].x == (std::vector<double>{6.0, 6.0}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sweep_command)

BOOST_AUTO_TEST_CASE(threaded_and_mpi_runs_give_the_same_points) {
  const fs::path dir = test::scratch_dir(kModule);
  const std::string cache = " --cache " + test::cache_dir("sweep").string();
  const auto [rc, err] = run_railvv(kCheapSweep + cache + " --jobs 2 --out " + (dir / "threaded").string());
  BOOST_REQUIRE_MESSAGE(rc == 0, err);
  const std::string csv = read(dir / "threaded" / "points.csv");
  BOOST_TEST(lines_of(dir / "threaded" / "points.csv") == 7u);  // header, nominal, 5 speeds
  BOOST_TEST(csv.find("index,status,run.speed_kmh [km/h],") == 0u);
  // Under the sanitizers, LeakSanitizer reports what Open MPI allocates in MPI_Init and never frees
  // (in libmpi and in the components it unloads at MPI_Finalize, so most frames have no module
  // name to suppress by): leak checking is off for the ranks only. The same sweep code is leak-checked
  // in the threaded runs of this module; MpiWorld holds no heap memory of its own past a call.
  const std::string mpi = "ASAN_OPTIONS=${ASAN_OPTIONS:-}:detect_leaks=0 mpirun --allow-run-as-root --oversubscribe -n 2 " +
                          railvv::test::railvv_binary() + " " + kCheapSweep + cache + " --out " + (dir / "mpi").string() +
                          " >/dev/null 2>&1";
  BOOST_REQUIRE_EQUAL(std::system(mpi.c_str()), 0);
  BOOST_TEST(without_wall_time(read(dir / "mpi" / "points.csv")) == without_wall_time(csv));
  const std::string description = read(dir / "mpi" / "sweep.json");
  BOOST_TEST(description.find("\"integrator\": \"fast\"") != std::string::npos);
  BOOST_TEST(description.find("model_version") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_killed_sweep_resumes_to_the_uninterrupted_result) {
  const fs::path dir = test::scratch_dir(kModule);
  const std::string cache = " --cache " + test::cache_dir("sweep").string();
  const auto [rc, err] = run_railvv(kCheapSweep + cache + " --jobs 1 --out " + (dir / "whole").string());
  BOOST_REQUIRE_MESSAGE(rc == 0, err);
  const fs::path part = dir / "part";
  const std::string start = railvv::test::railvv_binary() + " " + kCheapSweep + cache + " --jobs 1 --out " + part.string() +
                            " >/dev/null 2>&1 & echo $!";
  FILE* pipe = ::popen(start.c_str(), "r");
  BOOST_REQUIRE(pipe);
  int pid = 0;
  BOOST_REQUIRE(std::fscanf(pipe, "%d", &pid) == 1);
  ::pclose(pipe);
  // Kill it once two points are done and before it ends.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines_of(part / "points.jsonl") < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  BOOST_REQUIRE_EQUAL(std::system(("kill -9 " + std::to_string(pid) + " 2>/dev/null").c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::size_t done = lines_of(part / "points.jsonl");
  BOOST_TEST_MESSAGE("killed after " << done << " of 6 points");
  BOOST_REQUIRE(done < 6u);
  const auto [rc2, err2] = run_railvv(kCheapSweep + cache + " --jobs 1 --out " + part.string());
  BOOST_REQUIRE_MESSAGE(rc2 == 0, err2);
  BOOST_TEST(err2.find("resuming, " + std::to_string(done) + " of 6 points already done") != std::string::npos);
  BOOST_TEST(without_wall_time(read(part / "points.csv")) == without_wall_time(read(dir / "whole" / "points.csv")));
  // Another command on the same folder is refused.
  const auto [rc3, err3] = run_railvv(kCheapSweep + " --vary contact.friction=0.3" + cache + " --out " + part.string());
  BOOST_TEST(rc3 == 2);
  BOOST_TEST(err3.find("holds a different sweep") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_with_the_message_before_any_point) {
  const fs::path out = test::scratch_dir(kModule) / "bad";
  const std::string flat = "sweep --case validation/coupled/wheel-flat-tangent --out " + out.string() + " ";
  const auto check = [&](const std::string& args, const std::string& expected) {
    const auto [rc, err] = run_railvv(args);
    BOOST_TEST(rc == 2, args);
    BOOST_TEST(err.find(expected) != std::string::npos, args << ": " << err);
    BOOST_TEST(!fs::exists(out / "points.jsonl"), args);
  };
  check(flat + "--vary excitation.no_such_key=1", "unknown key 'excitation.no_such_key'");
  check(flat + "--vary wheelset.model=1:2", "key 'wheelset.model': expected a string");
  check(flat + "--vary run.speed_kmh=", "empty");
  check(flat + "--vary run.speed_kmh=100:200 --design lhs:0", "lhs:0");
  check("sweep --case validation/no/such-case --vary run.speed_kmh=100 --out " + out.string(), "no such case");
}

BOOST_AUTO_TEST_CASE(each_varied_key_has_its_column_and_the_others_read_nominal) {
  const fs::path out = test::scratch_dir(kModule) / "two-keys";
  const auto [rc, err] = run_railvv("sweep --case verification/simulation/steady-state-balance --vary run.speed_kmh=100 "
                                    "--vary contact.friction=0.3 --cache " + test::cache_dir("sweep").string() + " --out " +
                                    out.string());
  BOOST_REQUIRE_MESSAGE(rc == 0, err);
  const std::string csv = read(out / "points.csv");
  BOOST_TEST(csv.find("index,status,run.speed_kmh [km/h],contact.friction [-],") == 0u);
  BOOST_TEST(csv.find("\n0,ok,nominal,nominal,") != std::string::npos);
  BOOST_TEST(csv.find("\n1,ok,100,nominal,") != std::string::npos);
  BOOST_TEST(csv.find("\n2,ok,nominal,0.3,") != std::string::npos);
  // The figures of an oat sweep: a tornado per quantity, a line plot per key.
  BOOST_TEST(fs::exists(out / "figures" / "tornado-lateral_sum_N.svg"));
  BOOST_TEST(fs::exists(out / "figures" / "line-contact.friction.png"));
}

BOOST_AUTO_TEST_CASE(a_point_that_fails_is_recorded_and_the_sweep_exits_1) {
  // The conicity case's configuration is what it checks (a conical wheelset, the built-in
  // profiles): it reads no deck, so an override reaches nothing, the two varied points fail (the
  // nominal one runs) and the sweep exits 1, as a failed check does.
  const fs::path out = test::scratch_dir(kModule) / "failing";
  const auto [rc, err] = run_railvv("sweep --case verification/contact/conicity --vary track.sleepers=20,30 --no-figures --out " +
                                out.string());
  BOOST_TEST(rc == 1, err);
  const std::string csv = read(out / "points.csv");
  BOOST_TEST(csv.find("\n0,ok,nominal,") != std::string::npos);
  BOOST_TEST(csv.find("\n1,failed,20,") != std::string::npos);
  BOOST_TEST(csv.find("the case read no deck") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
