#define BOOST_TEST_MODULE harness
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/all_cases.hpp"
#include "bench/checks.hpp"
#include "harness/runner.hpp"
#include <nlohmann/json.hpp>
#include "references/check_table.hpp"
#include "bench/number_format.hpp"
#include "reports/line_envelope.hpp"
#include "reports/regression.hpp"
#include "reports/report.hpp"
#include "tests/support.hpp"

namespace fs = std::filesystem;
using namespace railvv;
using harness::Status;

namespace {

constexpr char kModule[] = "harness";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

// A repository root with a references/ folder in this process's scratch folder, removed at the
// end of the test.
struct ScratchRoot {
  fs::path dir;
  ScratchRoot() {
    static int roots = 0;
    dir = test::scratch_dir(kModule) / ("root-" + std::to_string(roots++));
    fs::create_directories(dir / "references");
  }
  ~ScratchRoot() { fs::remove_all(dir); }
  fs::path write(const std::string& relative, const std::string& text) const {
    const fs::path p = dir / "references" / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
};

const char* kColumns = "quantity,unit,reference,abs_tol,rel_tol,rationale,provenance\n";
const std::string kHeader = std::string("# references: analytic\n") + kColumns;
const std::string kPaperHeader = std::string("# references: paper\n") + kColumns;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

harness::Case make_case(const std::string& id, std::function<harness::Outcome(const harness::CaseContext&)> run) {
  harness::Case c;
  c.id = id;
  c.title = "test case " + id;
  c.quick = true;
  c.run = std::move(run);
  return c;
}

harness::BenchOptions quiet_options(const ScratchRoot& root) {
  harness::BenchOptions o;
  o.source_dir = root.dir;
  o.cache_dir = root.dir / "cache";
  o.progress.quiet = true;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check_tables)

BOOST_AUTO_TEST_CASE(reads_rows_provenance_and_closed_form) {
  ScratchRoot root;
  const auto f = root.write("t.csv", std::string("# references: paper\n# Source: a closed form\n# second line\n") + kColumns +
                                         "f_Hz,Hz,closed-form,,0.005,\"mesh converged, 0.1 %\",\"Timoshenko, eq. 3\"\n"
                                         "F_N,N,69570,50,,target,\"Table 2, p. 10\"\n");
  const auto t = references::read_check_table(f);
  BOOST_TEST((t.kind == references::ReferenceKind::paper));
  BOOST_TEST(t.header_comments.size() == 2u);
  BOOST_TEST(t.header_comments[0] == "Source: a closed form");
  BOOST_REQUIRE(t.rows.size() == 2u);
  BOOST_TEST(t.rows[0].closed_form());
  BOOST_TEST(t.rows[0].rationale == "mesh converged, 0.1 %");
  BOOST_TEST(*t.rows[1].reference == 69570.0);
  BOOST_TEST(t.rows[1].allowed_deviation(69570.0) == 50.0);
}

BOOST_AUTO_TEST_CASE(kind_line_is_required_and_named) {
  ScratchRoot root;
  for (const std::string first : {"# Source: a closed form\n", "# references: closed form\n", "# references: paper \n",
                                  ""}) {
    const auto f = root.write("k.csv", first + kColumns + "q,Hz,1,0.1,,r,p\n");
    try {
      references::read_check_table(f);
      BOOST_ERROR("no error for a table starting with '" + first + "'");
    } catch (const references::ReferenceError& e) {
      const std::string what = e.what();
      BOOST_TEST(what.find(f.string() + ":1: expected the first line '# references: analytic'") != std::string::npos, what);
    }
  }
  for (const auto& [line, kind] : {std::pair{"analytic", references::ReferenceKind::analytic},
                                   std::pair{"paper", references::ReferenceKind::paper},
                                   std::pair{"measured", references::ReferenceKind::measured}}) {
    const auto f = root.write("k.csv", std::string("# references: ") + line + "\r\n" + kColumns + "q,Hz,1,0.1,,r,p\n");
    BOOST_TEST((references::read_check_table(f).kind == kind));
    BOOST_TEST(references::to_string(kind) == std::string(line));
  }
}

// Every case's check table (references/<id>.csv) says the kind of its references. The other CSV
// files under references/ (input ranges, spectra, profiles) are data, not check tables.
BOOST_AUTO_TEST_CASE(every_repository_table_has_its_kind) {
  int tables = 0;
  const harness::CaseRegistry registry = harness::all_cases();
  for (const harness::Case& c : registry.cases()) {
    const fs::path table = railvv::test::source_dir() / "references" / (c.id + ".csv");
    BOOST_TEST_INFO(table.string());
    BOOST_CHECK_NO_THROW(references::read_check_table(table));
    ++tables;
  }
  BOOST_TEST(tables > 30);
}

BOOST_AUTO_TEST_CASE(missing_file_is_named) {
  try {
    references::read_check_table("/nonexistent/x.csv");
    BOOST_FAIL("no error");
  } catch (const references::ReferenceError& e) {
    BOOST_TEST(std::string(e.what()).find("/nonexistent/x.csv") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(missing_column_is_named) {
  ScratchRoot root;
  const auto f = root.write("t.csv", "# references: analytic\nquantity,unit,reference,abs_tol,rel_tol,provenance\nq,Hz,1,0.1,,p\n");
  try {
    references::read_check_table(f);
    BOOST_FAIL("no error");
  } catch (const references::ReferenceError& e) {
    BOOST_TEST(std::string(e.what()).find("rationale") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(bad_number_names_line) {
  ScratchRoot root;
  const auto f = root.write("t.csv", std::string(kHeader) + "q,Hz,1,0.1,,r,p\nq2,Hz,abc,0.1,,r,p\n");
  try {
    references::read_check_table(f);
    BOOST_FAIL("no error");
  } catch (const references::ReferenceError& e) {
    const std::string m = e.what();
    // line 4: the kind line, the column names, the good row, then the bad one
    BOOST_TEST(m.find(":4:") != std::string::npos);
    BOOST_TEST(m.find("abc") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(tolerance_and_rationale_required) {
  ScratchRoot root;
  BOOST_CHECK_THROW(references::read_check_table(root.write("a.csv", std::string(kHeader) + "q,Hz,1,,,r,p\n")),
                    references::ReferenceError);
  BOOST_CHECK_THROW(references::read_check_table(root.write("b.csv", std::string(kHeader) + "q,Hz,1,0.1,,,p\n")),
                    references::ReferenceError);
  BOOST_CHECK_THROW(references::read_check_table(root.write("c.csv", std::string(kHeader) + "q,Hz,1,-0.1,,r,p\n")),
                    references::ReferenceError);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(check_verdicts)

references::CheckTable table_of(const ScratchRoot& root, const std::string& rows) {
  return references::read_check_table(root.write("v.csv", std::string(kHeader) + rows));
}

BOOST_AUTO_TEST_CASE(within_tolerance_passes_outside_fails) {
  ScratchRoot root;
  const auto t = table_of(root, "a,Hz,100,,0.01,r,p\nb,Hz,100,,0.01,r,p\n");
  harness::Outcome o;
  o.measure("a", 100.9);
  o.measure("b", 101.1);
  const auto checks = harness::evaluate_checks(t, o);
  BOOST_REQUIRE(checks.size() == 2u);
  BOOST_TEST((checks[0].status == Status::pass));
  BOOST_TEST(checks[0].margin == 0.1, boost::test_tools::tolerance(1e-9));
  BOOST_TEST((checks[1].status == Status::fail));
  BOOST_TEST(checks[1].margin < 0.0);
  BOOST_TEST((harness::overall_status(checks) == Status::fail));
}

BOOST_AUTO_TEST_CASE(absolute_or_relative_whichever_is_larger) {
  ScratchRoot root;
  const auto t = table_of(root, "a,N,1000,50,0.01,r,p\n");
  harness::Outcome o;
  o.measure("a", 1049.0);
  BOOST_TEST((harness::evaluate_checks(t, o)[0].status == Status::pass));
}

BOOST_AUTO_TEST_CASE(closed_form_is_used_and_required) {
  ScratchRoot root;
  const auto t = table_of(root, "a,Hz,closed-form,,0.001,r,p\nb,Hz,closed-form,,0.001,r,p\nc,Hz,5,,0.001,r,p\n");
  harness::Outcome o;
  o.measure("a", 250.1, 250.0);
  o.measure("b", 250.0);          // closed-form row without its closed-form value
  o.measure("c", 5.0, 5.0);       // numeric row given a closed-form value
  const auto checks = harness::evaluate_checks(t, o);
  BOOST_TEST((checks[0].status == Status::pass));
  BOOST_TEST(checks[0].reference == 250.0);
  BOOST_TEST((checks[1].status == Status::error));
  BOOST_TEST((checks[2].status == Status::error));
}

BOOST_AUTO_TEST_CASE(unmeasured_extra_and_nonfinite_are_errors) {
  ScratchRoot root;
  const auto t = table_of(root, "a,Hz,1,0.1,,r,p\nb,Hz,1,0.1,,r,p\n");
  harness::Outcome o;
  o.measure("b", std::nan(""));
  o.measure("zzz", 1.0);
  const auto checks = harness::evaluate_checks(t, o);
  BOOST_REQUIRE(checks.size() == 3u);
  BOOST_TEST((checks[0].status == Status::error));  // a: not measured
  BOOST_TEST((checks[1].status == Status::error));  // b: NaN
  BOOST_TEST((checks[2].status == Status::error));  // zzz: no row
  BOOST_TEST((harness::overall_status(checks) == Status::error));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(runner)

BOOST_AUTO_TEST_CASE(fail_error_and_pass_are_reported_and_all_run) {
  ScratchRoot root;
  root.write("verification/t/pass.csv", std::string(kHeader) + "x,m,1,0.01,,r,p\n");
  root.write("verification/t/fail.csv", std::string(kHeader) + "x,m,1,0.01,,r,p\n");
  root.write("verification/t/throws.csv", std::string(kHeader) + "x,m,1,0.01,,r,p\n");
  harness::CaseRegistry reg;
  reg.add(make_case("verification/t/fail", [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("x", 1.5);
    return o;
  }));
  reg.add(make_case("verification/t/throws", [](const harness::CaseContext&) -> harness::Outcome {
    throw std::runtime_error("deck.toml:3: boom");
  }));
  reg.add(make_case("verification/t/pass", [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("x", 1.001);
    harness::Figure f;
    f.name = "line";
    f.title = "a line";
    f.series.push_back({"y=x", {1, 2, 3}, {1, 2, 3}});
    o.add_figure(f);
    return o;
  }));
  auto opts = quiet_options(root);
  opts.jobs = 2;
  opts.report_dir = root.dir / "report";
  const auto s = harness::run_cases(reg, opts);
  BOOST_REQUIRE(s.cases.size() == 3u);
  BOOST_TEST(s.cases[0].id == "verification/t/fail");  // registration order kept with 2 jobs
  BOOST_TEST((s.cases[0].status == Status::fail));
  BOOST_TEST((s.cases[1].status == Status::error));
  BOOST_TEST(s.cases[1].error.find("boom") != std::string::npos);
  BOOST_TEST((s.cases[2].status == Status::pass));
  BOOST_TEST(s.exit_code() == 1);
  BOOST_TEST(s.table().find("ERROR: deck.toml:3: boom") != std::string::npos);
  BOOST_TEST(s.totals() == "bench: 1 passed, 2 failed");

  const std::string junit = slurp(opts.report_dir / "junit.xml");
  BOOST_TEST(junit.find("<failure message=\"measured 1.5 m, reference 1 m") != std::string::npos);
  BOOST_TEST(junit.find("<error message=\"deck.toml:3: boom\"") != std::string::npos);
  for (const char* f : {"results.json", "summary.md", "index.html", "cases/verification.t.pass.json"}) {
    BOOST_TEST(fs::exists(opts.report_dir / f), f);
  }
  BOOST_TEST(fs::file_size(opts.report_dir / "figures/verification.t.pass/line.png") > 0u);
  BOOST_TEST(slurp(opts.report_dir / "index.html").find("figures/verification.t.pass/line.svg") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(all_pass_exits_zero_and_only_filters) {
  ScratchRoot root;
  root.write("verification/a/one.csv", std::string(kHeader) + "x,m,1,0.01,,r,p\n");
  root.write("verification/b/two.csv", std::string(kHeader) + "x,m,1,0.01,,r,p\n");
  harness::CaseRegistry reg;
  int runs_of_two = 0;
  auto run_one = [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("x", 1.0);
    return o;
  };
  reg.add(make_case("verification/a/one", run_one));
  reg.add(make_case("verification/b/two", [&](const harness::CaseContext& c) {
    ++runs_of_two;
    return run_one(c);
  }));
  auto opts = quiet_options(root);
  opts.only = "verification/a/*";
  const auto s = harness::run_cases(reg, opts);
  BOOST_REQUIRE(s.cases.size() == 1u);
  BOOST_TEST(s.cases[0].id == "verification/a/one");
  BOOST_TEST(runs_of_two == 0);
  BOOST_TEST(s.exit_code() == 0);
  opts.only = "nothing*";
  BOOST_TEST(harness::run_cases(reg, opts).exit_code() == 1);  // nothing ran is not a pass
}

BOOST_AUTO_TEST_CASE(quick_selects_quick_cases) {
  harness::CaseRegistry reg;
  auto c = make_case("verification/a/slow", [](const harness::CaseContext&) { return harness::Outcome{}; });
  c.quick = false;
  reg.add(c);
  BOOST_TEST(reg.select("", true).empty());
  BOOST_TEST(reg.select("", false).size() == 1u);
}

BOOST_AUTO_TEST_CASE(missing_reference_table_is_an_error) {
  ScratchRoot root;
  harness::CaseRegistry reg;
  reg.add(make_case("verification/a/none", [](const harness::CaseContext&) { return harness::Outcome{}; }));
  const auto s = harness::run_cases(reg, quiet_options(root));
  BOOST_TEST((s.cases[0].status == Status::error));
  BOOST_TEST(s.cases[0].error.find("verification/a/none.csv") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_ids_are_rejected) {
  harness::CaseRegistry reg;
  auto run = [](const harness::CaseContext&) { return harness::Outcome{}; };
  BOOST_CHECK_THROW(reg.add(make_case("train/x", run)), std::logic_error);  // no kind
  BOOST_CHECK_THROW(reg.add(make_case("verification", run)), std::logic_error);
  BOOST_CHECK_THROW(reg.add(make_case("verification/X", run)), std::logic_error);
  reg.add(make_case("verification/x", run));
  BOOST_CHECK_THROW(reg.add(make_case("verification/x", run)), std::logic_error);
}

// A topic file's table holds only ids of its folder and topic, and a case's kind is its id's.
BOOST_AUTO_TEST_CASE(a_table_holds_only_its_files_topic) {
  harness::CaseRegistry reg;
  auto run = [](const harness::CaseContext&) { return harness::Outcome{}; };
  try {
    reg.add_table("verification/track_cases.cpp", {make_case("verification/wheelset/x", run)});
    BOOST_FAIL("an id of another topic was accepted");
  } catch (const std::logic_error& e) {
    BOOST_TEST(std::string(e.what()).find("verification/track_cases.cpp") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("'verification/track/'") != std::string::npos);
  }
  BOOST_CHECK_THROW(reg.add_table("validation/track_cases.cpp", {make_case("verification/track/x", run)}),
                    std::logic_error);  // the folder is the kind
  reg.add_table("calibration/track_part_cases.cpp", {make_case("calibration/track/y", run)});
  BOOST_TEST(reg.cases().size() == 1u);
  BOOST_TEST((reg.cases()[0].kind() == harness::CaseKind::calibration));
  BOOST_TEST((harness::kind_of("validation/coupled/x") == harness::CaseKind::validation));
  BOOST_CHECK_THROW(harness::kind_of("verificationx/a/b"), std::logic_error);
}

// Every case of the repository is written in a topic file of its id's folder and topic
// (`<kind>/<topic>_cases.cpp` or `<kind>/<topic>_<part>_cases.cpp`), so that an id says where it is.
BOOST_AUTO_TEST_CASE(every_case_is_in_the_file_its_id_names) {
  const harness::CaseRegistry registry = harness::all_cases();
  for (const harness::Case& c : registry.cases()) {
    const auto first = c.id.find('/'), second = c.id.find('/', first + 1);
    const std::string kind = c.id.substr(0, first), topic = c.id.substr(first + 1, second - first - 1);
    int holders = 0;
    for (const auto& entry : fs::directory_iterator(railvv::test::source_dir() / kind)) {
      const std::string name = entry.path().filename().string();
      const bool of_topic = name == topic + "_cases.cpp" ||
                            (name.rfind(topic + "_", 0) == 0 && name.size() > 10 &&
                             name.compare(name.size() - 10, 10, "_cases.cpp") == 0);
      if (of_topic && slurp(entry.path()).find("\"" + c.id + "\"") != std::string::npos) ++holders;
    }
    BOOST_TEST_INFO(c.id);
    BOOST_TEST(holders == 1);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command_line)

int run_binary(const std::string& args) {
  const int rc = std::system((railvv::test::railvv_binary() + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

BOOST_AUTO_TEST_CASE(exit_codes) {
  BOOST_TEST(run_binary("list") == 0);
  BOOST_TEST(run_binary("bench --only 'no-such-case*' --report " + (test::scratch_dir(kModule) / "none").string()) == 3);
  BOOST_TEST(run_binary("no-such-command") == 3);
}

// What a report measured, as results.json holds it: "<case> <quantity>" -> the JSON number (or
// null), for every check and every reported value.
std::map<std::string, nlohmann::json> measurements(const fs::path& results_json) {
  std::map<std::string, nlohmann::json> m;
  const nlohmann::json results = nlohmann::json::parse(slurp(results_json));
  for (const auto& c : results.at("cases")) {
    for (const auto& k : c["checks"]) m[c["id"].get<std::string>() + " " + k["quantity"].get<std::string>()] = k["measured"];
    for (const auto& p : c["reported"]) m[c["id"].get<std::string>() + " " + p["quantity"].get<std::string>()] = p["value"];
  }
  return m;
}

// Cases running side by side share the process and the cache, not their results: the cheap quick
// cases of the signal, excitation, contact and simulation parts (ten, a few seconds) measure the
// same doubles, bit for bit, on one thread and on two.
constexpr char kDeterminismCases[] = "verification/[ces]*";

BOOST_AUTO_TEST_CASE(one_job_and_two_jobs_measure_bit_for_bit_the_same) {
  const fs::path dir = test::scratch_dir(kModule) / "jobs";
  const std::string cases = "bench --quick --no-figures --only '" + std::string(kDeterminismCases) + "'";
  for (const char* jobs : {"1", "2"}) {
    const int rc = run_binary(cases + " --jobs " + jobs + " --report " + (dir / jobs).string());
    BOOST_REQUIRE(rc == 0 || rc == 1);  // 1: a check failed, still measured
  }
  const auto one = measurements(dir / "1" / "results.json"), two = measurements(dir / "2" / "results.json");
  BOOST_TEST(one.size() >= 6u);
  BOOST_TEST(one.size() == two.size());
  for (const auto& [what, value] : one) {
    BOOST_TEST_CONTEXT(what) {
      BOOST_REQUIRE(two.count(what) == 1u);
      BOOST_TEST(value.dump() == two.at(what).dump());  // the shortest text that reads back to the same double
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(figures)

// A long signal drawn through line_envelope: each of the 2 * columns equal x bins must keep its
// own lowest and highest value (a thinning that averaged, or kept every k-th point, would lose
// the narrow spikes planted here), its first and last point, and nothing not in the data.
BOOST_AUTO_TEST_CASE(a_long_line_keeps_every_bins_extremes) {
  const int columns = 100, bins = 2 * columns;
  const std::size_t n = 200003;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 1e-5 * double(i);
    y[i] = std::sin(40.0 * x[i]) + 0.1 * std::sin(1.7e4 * x[i]) + (i % 997 == 0 ? 5.0 * std::cos(double(i)) : 0.0);
  }
  const reports::Polyline drawn = reports::line_envelope(x, y, columns, false);
  BOOST_TEST(drawn.x.size() == drawn.y.size());
  BOOST_TEST(drawn.x.size() <= std::size_t(4 * bins));
  BOOST_TEST(drawn.x.size() >= std::size_t(2 * bins));
  BOOST_TEST(drawn.x.front() == x.front());
  BOOST_TEST(drawn.x.back() == x.back());
  BOOST_TEST(std::is_sorted(drawn.x.begin(), drawn.x.end()));
  const double span = x.back() - x.front();
  auto bin_of = [&](double v) { return std::min(bins - 1, int((v - x.front()) / span * bins)); };
  std::vector<double> low(bins, 1e300), high(bins, -1e300), drawn_low(bins, 1e300), drawn_high(bins, -1e300);
  for (std::size_t i = 0; i < n; ++i) {
    low[bin_of(x[i])] = std::min(low[bin_of(x[i])], y[i]);
    high[bin_of(x[i])] = std::max(high[bin_of(x[i])], y[i]);
  }
  for (std::size_t k = 0; k < drawn.x.size(); ++k) {
    const auto i = std::size_t(std::llround(drawn.x[k] / 1e-5));
    BOOST_TEST_REQUIRE(i < n);
    BOOST_TEST(drawn.y[k] == y[i]);  // a sample of the data, not a new value
    drawn_low[bin_of(drawn.x[k])] = std::min(drawn_low[bin_of(drawn.x[k])], drawn.y[k]);
    drawn_high[bin_of(drawn.x[k])] = std::max(drawn_high[bin_of(drawn.x[k])], drawn.y[k]);
  }
  for (int b = 0; b < bins; ++b) {
    BOOST_TEST(drawn_low[b] == low[b]);
    BOOST_TEST(drawn_high[b] == high[b]);
  }
}

// On a log axis the bins are equal in log10 x: a log-spaced spectrum of 100 000 points keeps the
// peak of its lowest decade (a linear binning would merge the whole decade into one bin's 4 points).
BOOST_AUTO_TEST_CASE(a_log_axis_bins_in_decades) {
  const std::size_t n = 100000;
  std::vector<double> f(n), a(n);
  for (std::size_t i = 0; i < n; ++i) {
    f[i] = std::pow(10.0, 1.0 + 3.0 * double(i) / double(n - 1));  // 10 Hz .. 10 kHz
    a[i] = 1.0 / f[i] + (i == 1234 ? 1.0 : 0.0);
  }
  const reports::Polyline drawn = reports::line_envelope(f, a, 50, true);
  BOOST_TEST(drawn.x.size() <= std::size_t(4 * 100));
  const std::size_t in_first_decade = std::count_if(drawn.x.begin(), drawn.x.end(), [](double v) { return v < 100.0; });
  BOOST_TEST(in_first_decade >= std::size_t(2 * 100 / 3));
  BOOST_TEST((std::find(drawn.x.begin(), drawn.x.end(), f[1234]) != drawn.x.end()));
}

BOOST_AUTO_TEST_CASE(short_or_unordered_series_are_drawn_whole) {
  std::vector<double> x(800), y(800);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = double(i), y[i] = std::sin(double(i));
  BOOST_TEST(reports::line_envelope(x, y, 100, false).x.size() == x.size());  // at most 8 points per column
  std::vector<double> loop_x(10000), loop_y(10000);
  for (std::size_t i = 0; i < loop_x.size(); ++i) loop_x[i] = std::cos(1e-3 * double(i)), loop_y[i] = std::sin(1e-3 * double(i));
  BOOST_TEST(reports::line_envelope(loop_x, loop_y, 100, false).x.size() == loop_x.size());  // x goes back: not a signal
  BOOST_TEST(test::error_of([&] { reports::line_envelope(x, {1.0}, 100, false); }).find("800 x values for 1 y values") !=
             std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(regression)

harness::CaseResult result_of(const std::string& id, std::vector<std::pair<std::string, double>> checks,
                              std::vector<std::pair<std::string, double>> reported) {
  harness::CaseResult r;
  r.id = id;
  r.status = Status::pass;
  for (const auto& [q, v] : checks) {
    r.checks.push_back({.quantity = q, .unit = "m", .measured = v, .allowed = 1e-9, .rationale = "r",
                        .provenance = "p", .status = Status::pass, .message = ""});
  }
  for (const auto& [q, v] : reported) r.reported.push_back({q, v, "Hz"});
  return r;
}

BOOST_AUTO_TEST_CASE(rule_is_relative_symmetric_and_exact_at_zero) {
  using reports::moved;
  BOOST_TEST(!moved(0.0, 0.0, 1e-6));
  BOOST_TEST(moved(0.0, 1e-300, 1e-6));               // away from an exact zero
  BOOST_TEST(!moved(100.0, 100.0 + 0.9e-4, 1e-6));    // within 1e-6 of the larger
  BOOST_TEST(moved(100.0, 100.0 + 1.1e-4, 1e-6));
  BOOST_TEST(moved(100.0 + 1.1e-4, 100.0, 1e-6));     // symmetric
  BOOST_TEST(moved(-1.0, 1.0, 1.5));                  // a change of sign is a relative change of 2
  BOOST_TEST(!moved(-1.0, 1.0, 2.0));
  // A round-off residual is judged on its check's band (1e-9): a change of 4e-16 is below a
  // millionth of it, one of 1e-14 above.
  BOOST_TEST(!moved(1e-16, 5e-16, 1e-6, 1e-9));
  BOOST_TEST(moved(1e-16, 1e-14, 1e-6, 1e-9));
  BOOST_TEST(moved(1e-16, 5e-16, 1e-6, 0.0));         // a reported value has no band
  BOOST_TEST(!moved(std::nan(""), std::nan(""), 1e-6));
  BOOST_TEST(moved(std::nan(""), 1.0, 1e-6));
  BOOST_TEST(moved(1.0, INFINITY, 1e-6));
}

BOOST_AUTO_TEST_CASE(moved_removed_added_and_not_run) {
  reports::Baseline old;
  old.file = "old/results.json";
  for (const auto& r : {result_of("verification/a/one", {{"x", 1.0}, {"gone", 2.0}}, {{"f", 50.0}}),
                        result_of("verification/a/unselected", {{"x", 1.0}}, {}),
                        result_of("verification/a/deleted", {{"x", 1.0}}, {})}) {
    old.cases[r.id] = reports::recorded_quantities(r);
  }
  const std::vector<harness::CaseResult> now = {
      result_of("verification/a/one", {{"x", 1.0}, {"new", 3.0}}, {{"f", 50.001}}),
      result_of("verification/a/fresh", {{"x", 1.0}}, {})};
  const auto cmp = reports::compare_with_baseline(now, old, 1e-6, [](const std::string& id) {
    return id != "verification/a/deleted";
  });
  BOOST_REQUIRE(cmp.changes.size() == 3u);
  BOOST_TEST(cmp.changes[0].test_name() == "regression/verification/a/one/gone");
  BOOST_TEST((cmp.changes[0].kind == reports::QuantityChange::Kind::removed));
  BOOST_TEST(cmp.changes[1].test_name() == "regression/verification/a/one/f");
  BOOST_TEST((cmp.changes[1].kind == reports::QuantityChange::Kind::moved));
  BOOST_TEST(cmp.changes[1].relative_change() == 0.001 / 50.001, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(cmp.changes[2].quantity() == "new");
  BOOST_TEST((cmp.changes[2].kind == reports::QuantityChange::Kind::added));
  BOOST_TEST(cmp.compared_cases == 1u);
  BOOST_TEST(cmp.compared_quantities == 2u);  // x and f; gone is removed
  BOOST_TEST(cmp.not_run == std::vector<std::string>{"verification/a/unselected"});
  BOOST_TEST(cmp.removed_cases == std::vector<std::string>{"verification/a/deleted"});
  BOOST_TEST(cmp.added_cases == std::vector<std::string>{"verification/a/fresh"});
  BOOST_TEST(cmp.regressions() == 3u);  // moved f, removed gone, removed case
  BOOST_TEST(cmp.table().find("50.001 Hz (reported)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(values_are_shown_with_the_digits_that_tell_them_apart) {
  BOOST_TEST(harness::precision_to_tell(1.0, 1.0 + 3e-7) == 8);
  BOOST_TEST(harness::format_number(1.0 + 3e-7, 8) == "1.0000003");
  BOOST_TEST(harness::precision_to_tell(2.0, 2.0) == 17);
  BOOST_TEST(harness::format_number(1067.3712) == "1067.37");
  BOOST_TEST(harness::format_number(0.1, 17) == "0.10000000000000001");  // every digit, read back
  BOOST_TEST(harness::format_fixed(2.4217, 2) == "2.42");
  BOOST_TEST(harness::format_fixed(99.6, 0) == "100");
  BOOST_TEST(harness::format_scientific(3.2e-9, 4) == "3.2000e-09");
}

BOOST_AUTO_TEST_CASE(report_round_trips_and_records_regressions) {
  ScratchRoot root;
  root.write("verification/t/one.csv", std::string(kHeader) + "x,m,1,0.01,,r,p\n");
  double x = 1.0;
  harness::CaseRegistry reg;
  reg.add(make_case("verification/t/one", [&](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("x", x);
    o.report("r", 2.0 * x, "Hz");
    o.report("fixed", 7.0, "-");
    return o;
  }));
  auto opts = quiet_options(root);
  opts.report_dir = root.dir / "base";
  BOOST_REQUIRE(harness::run_cases(reg, opts).exit_code() == 0);

  opts.baseline = root.dir / "base/results.json";
  opts.report_dir = root.dir / "same";
  const auto same = harness::run_cases(reg, opts);
  BOOST_REQUIRE(same.regression.has_value());
  BOOST_TEST(same.regression->compared_quantities == 3u);
  BOOST_TEST(same.regression->changes.empty());
  BOOST_TEST(same.exit_code() == 0);

  x = 1.0 + 1e-5;  // still within the check's 0.01 m: only the comparison can see it
  opts.report_dir = root.dir / "moved";
  const auto s = harness::run_cases(reg, opts);
  BOOST_REQUIRE(s.regression.has_value());
  BOOST_REQUIRE(s.regression->changes.size() == 2u);
  BOOST_TEST(s.regression->changes[0].quantity() == "x");
  BOOST_TEST(s.regression->changes[1].quantity() == "r");
  BOOST_TEST((s.cases[0].status == Status::pass));
  BOOST_TEST(s.exit_code() == 1);
  BOOST_TEST(s.totals() == "bench: 1 passed, 0 failed; 2 regressions against the baseline");
  const std::string junit = slurp(opts.report_dir / "junit.xml");
  BOOST_TEST(junit.find("name=\"regression/verification/t/one/x\">\n      <failure") != std::string::npos);
  BOOST_TEST(junit.find("name=\"regression/verification/t/one/r\">\n      <failure") != std::string::npos);
  BOOST_TEST(junit.find("regression/verification/t/one/fixed") == std::string::npos);
  BOOST_TEST(slurp(opts.report_dir / "index.html").find("id=\"regressions\"") != std::string::npos);

  opts.regression_tolerance = 1e-4;  // a wider tolerance accepts the change
  BOOST_TEST(harness::run_cases(reg, opts).exit_code() == 0);
}

BOOST_AUTO_TEST_CASE(malformed_baselines_are_named) {
  ScratchRoot root;
  const auto error_for = [&](const std::string& text) {
    const fs::path f = root.write("results.json", text);
    try {
      reports::read_baseline(f);
    } catch (const reports::BaselineError& e) {
      const std::string m = e.what();
      BOOST_TEST(m.find(f.string()) != std::string::npos, m);
      return m;
    }
    BOOST_FAIL("no error for " + text);
    return std::string();
  };
  BOOST_TEST(error_for("{").find("not JSON") != std::string::npos);
  BOOST_TEST(error_for("[]").find("expected an object") != std::string::npos);
  BOOST_TEST(error_for("{\"passed\": 1}").find("cases: missing") != std::string::npos);
  BOOST_TEST(error_for("{\"cases\": [{\"id\": \"a\", \"checks\": [{\"quantity\": \"x\", \"measured\": \"1\"}], "
                       "\"reported\": []}]}")
                 .find("cases[0].checks[0].measured: expected a number or null, found string") != std::string::npos);
  BOOST_TEST(error_for("{\"cases\": [{\"id\": \"a\", \"checks\": []}]}").find("cases[0].reported: missing") !=
             std::string::npos);
  BOOST_TEST((reports::read_baseline(root.write("ok.json", "{\"quick\": true, \"cases\": []}")).quick == true));
  BOOST_TEST(test::error_of([] { reports::read_baseline("/nonexistent/results.json"); })
                 .find("/nonexistent/results.json: cannot be read") != std::string::npos);
  reports::Baseline quick;
  quick.file = "q.json";
  quick.quick = true;
  BOOST_CHECK_NO_THROW(quick.require_mode(true));
  BOOST_TEST(test::error_of([&] { quick.require_mode(false); }).find("q.json: the baseline ran with --quick") !=
             std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

// The bench binary against a baseline on a copy of the repository's data (RAILVV_ROOT), with one
// tabulated point of a reference profile moved by 3 um: exactly the two quantities computed from
// that file move, the check still passes, and the exit code says a regression.
BOOST_AUTO_TEST_SUITE(baseline_command)

struct CopiedRoot {
  fs::path dir = test::scratch_dir("harness") / "root";
  CopiedRoot() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(railvv::test::source_dir() / "references", dir / "references", fs::copy_options::recursive);
  }
  ~CopiedRoot() { fs::remove_all(dir.parent_path()); }

  // Runs `railvv bench ARGS` on this root; returns the exit code, the output in `output`.
  int bench(const std::string& args, std::string& output) const {
    const fs::path log = dir / "bench.log";
    const std::string cmd = "RAILVV_ROOT='" + dir.string() + "' " + railvv::test::railvv_binary() + " bench --no-figures --jobs 1 " +
                            args + " >'" + log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    output = slurp(log);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }

  void replace(const std::string& relative, const std::string& from, const std::string& to) const {
    const fs::path f = dir / relative;
    std::string text = slurp(f);
    const auto at = text.find(from);
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, relative + " no longer holds '" + from + "'");
    text.replace(at, from.size(), to);
    std::ofstream(f) << text;
  }
};

BOOST_AUTO_TEST_CASE(finds_exactly_what_moved) {
  const CopiedRoot root;
  const std::string two_cases = "--only 'verification/contact/[ph]*'";  // profiles and hertz
  const std::string base = (root.dir / "base/results.json").string();
  std::string out;
  BOOST_REQUIRE_MESSAGE(root.bench(two_cases + " --report '" + (root.dir / "base").string() + "'", out) == 0, out);

  // Unchanged data: the bench is deterministic, nothing moves at the default tolerance.
  BOOST_TEST(root.bench(two_cases + " --report '" + (root.dir / "same").string() + "' --baseline '" + base + "'",
                        out) == 0, out);
  BOOST_TEST(out.find(" 0 moved, 0 removed, 0 added; 0 cases removed") != std::string::npos, out);

  // One point of the MBench S1002 tabulation 3 um higher; only profiles runs (--only): hertz is
  // not run, not removed.
  root.replace("references/profiles/MBench_S1002_v3.prw", "9.6087544E+00\t4.9404526E-01",
               "9.6087544E+00\t4.9704526E-01");
  const fs::path moved = root.dir / "moved";
  BOOST_TEST(root.bench("--only verification/contact/profiles --report '" + moved.string() + "' --baseline '" + base +
                            "'", out) == 1, out);
  const auto json = nlohmann::json::parse(slurp(moved / "results.json"));
  BOOST_TEST(json["passed"] == 1);  // the check still passes: only the comparison sees the change
  std::set<std::string> names;
  for (const auto& c : json["regression"]["changes"]) {
    BOOST_TEST(c["change"] == "moved");
    BOOST_TEST(c["case"] == "verification/contact/profiles");
    names.insert(c["quantity"].get<std::string>());
  }
  const std::set<std::string> expected = {"s1002_max_deviation_m", "s1002_max_deviation_whole_definition_m"};
  BOOST_TEST(names == expected, boost::test_tools::per_element());
  BOOST_TEST(json["regression"]["not_run"] == nlohmann::json::array({"verification/contact/hertz"}));
  BOOST_TEST(json["regression"]["removed_cases"].empty());
  const std::string junit = slurp(moved / "junit.xml");
  for (const auto& q : expected) {
    BOOST_TEST(junit.find("name=\"regression/verification/contact/profiles/" + q + "\">\n      <failure") !=
               std::string::npos, q);
    BOOST_TEST(out.find("moved   verification/contact/profiles  " + q) != std::string::npos, out);
  }
  BOOST_TEST(out.find("2 regressions against the baseline") != std::string::npos, out);
}

BOOST_AUTO_TEST_CASE(malformed_baseline_is_bad_input_naming_the_file) {
  const CopiedRoot root;
  const fs::path bad = root.dir / "bad.json";
  std::ofstream(bad) << "{\"cases\": 3}";
  std::string out;
  BOOST_TEST(root.bench("--only verification/contact/hertz --report '" + (root.dir / "r").string() +
                            "' --baseline '" + bad.string() + "'", out) == 2, out);
  BOOST_TEST(out.find(bad.string() + ": cases: expected an array") != std::string::npos, out);
}

BOOST_AUTO_TEST_SUITE_END()

// The report in a real browser: headless Chromium driven by tests/browser_check.mjs over a report
// with a passing figure, a failing claim of the paper and a calibration case. The report and its
// screenshot stay in <build>/browser-report for a reader to look at.
BOOST_AUTO_TEST_SUITE(browser)

bool browser_installed() {
  return std::system("command -v chromium >/dev/null 2>&1 && command -v node >/dev/null 2>&1") == 0;
}

struct BrowserInstalled {
  boost::test_tools::assertion_result operator()(boost::unit_test::test_unit_id) const {
    boost::test_tools::assertion_result r(browser_installed());
    r.message() << "chromium or node is not installed (./railvv test --browser installs them): skipped";
    return r;
  }
};

// Runs the check on `index`; returns its exit code, its output in `output`.
int browser_check(const fs::path& index, const fs::path& screenshot, std::string& output) {
  const fs::path log = index.parent_path() / "browser-check.log";
  const std::string cmd = "node --experimental-websocket '" +
                          (railvv::test::source_dir() / "tests/browser_check.mjs").string() + "' '" +
                          index.string() + "' '" + screenshot.string() + "' >'" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  output = slurp(log);
  fs::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

BOOST_AUTO_TEST_CASE(report_renders_without_errors, *boost::unit_test::precondition(BrowserInstalled{})) {
  ScratchRoot root;
  root.write("verification/t/figure.csv", std::string(kHeader) + "x,m,closed-form,,0.01,r,closed form\n");
  root.write("validation/t/claim.csv", kPaperHeader + "peak_N,N,180000,,0.1,r,\"Fig. 13, p. 12\"\n");
  root.write("calibration/t/fit.csv", std::string(kHeader) + "misfit,-,0,0.01,,r,p\n");
  harness::CaseRegistry reg;
  reg.add(make_case("verification/t/figure", [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("x", 1.0, 1.0);
    harness::Figure f;
    f.name = "line";
    f.title = "a line";
    f.x_label = "x (m)";
    f.y_label = "y (m)";
    f.series.push_back({"y = x", {1, 2, 3}, {1, 2, 3}});
    o.add_figure(f);
    return o;
  }));
  auto claim = make_case("validation/t/claim", [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("peak_N", 155000.0);
    harness::Figure f;
    f.name = "force";
    f.title = "vertical force";
    f.series.push_back({"model", {0, 1, 2}, {120e3, 155e3, 120e3}});
    o.add_figure(f);
    return o;
  });
  reg.add(claim);
  auto fit = make_case("calibration/t/fit", [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("misfit", 0.001);
    return o;
  });
  reg.add(fit);
  auto opts = quiet_options(root);
  opts.report_dir = fs::path(railvv::test::railvv_binary()).parent_path() / "browser-report";
  fs::remove_all(opts.report_dir);
  harness::run_cases(reg, opts);
  const std::string html = slurp(opts.report_dir / "index.html");
  BOOST_TEST(html.find("<source srcset=\"figures/verification.t.figure/line.svg\" type=\"image/svg+xml\">") !=
             std::string::npos);
  BOOST_TEST(html.find("<td>not swept</td><td>FAIL</td><td><a href=\"#validation.t.claim--force\">") !=
             std::string::npos);  // the claim links its figure; the browser check follows the anchor

  std::string out;
  const fs::path screenshot = opts.report_dir / "first-screen.png";
  BOOST_TEST(browser_check(opts.report_dir / "index.html", screenshot, out) == 0, out);
  BOOST_TEST((fs::exists(screenshot) && fs::file_size(screenshot) > 0u));

  // The check can fail: a copy of the report without one SVG, and one with a console error.
  const fs::path broken = test::scratch_dir("harness") / "broken-report";
  fs::remove_all(broken);
  fs::copy(opts.report_dir, broken, fs::copy_options::recursive);
  fs::remove(broken / "figures/verification.t.figure/line.svg");
  BOOST_TEST(browser_check(broken / "index.html", broken / "shot.png", out) == 1, out);
  BOOST_TEST(out.find("image without pixels: file://" + (broken / "figures/verification.t.figure/line.svg").string()) !=
             std::string::npos, out);
  fs::copy_file(opts.report_dir / "figures/verification.t.figure/line.svg", broken / "figures/verification.t.figure/line.svg");
  std::ofstream(broken / "index.html", std::ios::app) << "<script>console.error('deliberate')</script>\n";
  BOOST_TEST(browser_check(broken / "index.html", broken / "shot.png", out) == 1, out);
  BOOST_TEST(out.find("console error: deliberate") != std::string::npos, out);
  fs::remove_all(broken);
}

BOOST_AUTO_TEST_SUITE_END()

// `railvv bench --deck USER.toml`: the user's configuration over the cases with analytic references.
BOOST_AUTO_TEST_SUITE(user_deck_command)

struct UserDeck {
  fs::path dir = test::scratch_dir("harness") / "user-deck";
  UserDeck() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~UserDeck() { fs::remove_all(dir); }

  // Runs `railvv bench ARGS` on the repository; returns the exit code, the output in `output`.
  int bench(const std::string& args, std::string& output) const {
    const fs::path log = dir / "bench.log";
    const std::string cmd = railvv::test::railvv_binary() + " bench --no-figures --jobs 2 " + args + " >'" +
                            log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    output = slurp(log);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
};

// The shipped section scaled by `factor` in y and r (the header comments dropped).
void write_scaled_section(const fs::path& out, double factor) {
  std::ifstream in(railvv::test::source_dir() / "references/wheelsets/trailer_920_s1002.csv");
  std::ofstream o(out);
  std::string line;
  o.precision(17);
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    if (line.rfind("y_m", 0) == 0) {
      o << line << "\n";
      continue;
    }
    o << factor * std::stod(line.substr(0, comma)) << "," << factor * std::stod(line.substr(comma + 1)) << "\n";
  }
}

std::map<std::string, double> measured_values(const nlohmann::json& results) {
  std::map<std::string, double> out;
  for (const auto& c : results["cases"]) {
    for (const auto& k : c["checks"]) {
      if (k["measured"].is_number()) out[c["id"].get<std::string>() + "/" + k["quantity"].get<std::string>()] = k["measured"];
    }
  }
  return out;
}

// In process: the configuration fills the keys a case's deck leaves open, keeps those it sets, and
// does not reach a case whose references are the paper's.
BOOST_AUTO_TEST_CASE(configuration_fills_open_keys_and_keeps_the_cases_own) {
  ScratchRoot root;
  root.write("verification/t/own.csv", kHeader + "pads,N/m,1,,10,r,p\nsleepers,-,1,,100,r,p\n");
  root.write("validation/t/paper.csv", kPaperHeader + "pads,N/m,1,,10,r,p\nsleepers,-,1,,100,r,p\n");
  root.write("verification/t/none.csv", kHeader + "x,-,1,0.1,,r,p\n");
  const auto run = [](const harness::CaseContext& ctx) {
    const deck::Deck d = ctx.parse_deck("[track]\nsleepers = 20\n", "own.toml");
    deck::DeckTable track = d.root().table("track");
    harness::Outcome o;
    o.measure("pads", track.number("pad_stiffness_N_per_m", 1e9, deck::Range::positive("N/m")));
    o.measure("sleepers", static_cast<double>(track.integer("sleepers", 70, 2, 1000)));
    return o;
  };
  harness::CaseRegistry reg;
  reg.add(make_case("verification/t/own", run));
  auto paper = make_case("validation/t/paper", run);
  reg.add(paper);
  reg.add(make_case("verification/t/none", [](const harness::CaseContext&) {
    harness::Outcome o;
    o.measure("x", 1.0);
    return o;
  }));
  auto opts = quiet_options(root);
  opts.user_deck = root.dir / "USER.toml";
  opts.configuration = {{"track.pad_stiffness_N_per_m", 3e8, "USER.toml:2:1"}, {"track.sleepers", 30L, "USER.toml:3:1"}};
  const auto s = harness::run_cases(reg, opts);
  BOOST_REQUIRE(s.cases.size() == 3u);
  const auto& own = s.cases[0];
  BOOST_TEST((own.configuration == harness::Configuration::user));
  BOOST_TEST(own.checks[0].measured == 3e8);  // open key: the user's
  BOOST_TEST(own.checks[1].measured == 20.0);  // the case's own deck sets it: kept
  BOOST_TEST(own.kept_keys == std::vector<std::string>{"track.sleepers"}, boost::test_tools::per_element());
  BOOST_TEST(own.notes.back().find("track.sleepers") != std::string::npos);
  BOOST_TEST(own.reference_kind == "analytic");
  const auto& p = s.cases[1];
  BOOST_TEST((p.configuration == harness::Configuration::paper_only));
  BOOST_TEST(p.checks[0].measured == 1e9);  // the paper's deck: no user value
  BOOST_TEST(p.reference_kind == "paper");
  BOOST_TEST((s.cases[2].configuration == harness::Configuration::own));
  const std::string table = s.table();
  BOOST_TEST(table.find("references  configuration") != std::string::npos, table);
  BOOST_TEST(table.find("paper       paper configuration only  PASS") != std::string::npos, table);
  BOOST_TEST(s.totals().find("on USER.toml: 1 case on the user's configuration, 1 paper configuration only, 1 on "
                             "their own") != std::string::npos, s.totals());

  // Without a user deck every case is on its own decks and the table has no configuration column.
  opts.user_deck.clear();
  opts.configuration.clear();
  const auto nominal = harness::run_cases(reg, opts);
  BOOST_TEST(nominal.cases[0].checks[0].measured == 1e9);
  BOOST_TEST((nominal.cases[0].configuration == harness::Configuration::paper));
  BOOST_TEST(nominal.table().find("configuration") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(analytic_cases_pass_on_the_users_track_and_wheelset) {
  const UserDeck u;
  // Pads of 300 MN/m instead of 1 GN/m; the shipped wheelset 2 % larger in every direction, its
  // rolling circle and radius with it (a path beside the deck, resolved against its folder).
  write_scaled_section(u.dir / "scaled_section.csv", 1.02);
  std::ofstream(u.dir / "USER.toml") << "[track]\npad_stiffness_N_per_m = 3e8\n"
                                        "[wheelset]\nsection = \"scaled_section.csv\"\n"
                                        "nominal_radius_m = 0.4692\nrolling_circle_y_m = 0.765\n";
  // Track and wheelset cases, the analytic ones and verification/wheelset/table1-mass (the paper's),
  // chosen to keep the two runs to a minute or two: continuous-limit, modal-truncation, p2-resonance,
  // pinned-pinned; cylinder, energy, mass-inertia, matrix-structure, table1-mass.
  const std::string only = "--quick --only 'verification/[tw]*/[cempt]*'";
  std::string out;
  const fs::path nominal = u.dir / "nominal", user = u.dir / "user";
  BOOST_REQUIRE_MESSAGE(u.bench(only + " --report '" + nominal.string() + "'", out) == 0, out);
  BOOST_TEST(u.bench(only + " --report '" + user.string() + "' --deck '" + (u.dir / "USER.toml").string() + "'", out) == 0,
             out);
  BOOST_TEST(out.find("paper configuration only") != std::string::npos, out);
  BOOST_TEST(out.find("; on USER.toml: ") != std::string::npos, out);

  const auto a = nlohmann::json::parse(slurp(nominal / "results.json"));
  const auto b = nlohmann::json::parse(slurp(user / "results.json"));
  BOOST_TEST(b["deck"] == (u.dir / "USER.toml").string());
  std::map<std::string, std::string> configuration;
  for (const auto& c : b["cases"]) {
    const std::string id = c["id"];
    configuration[id] = c["configuration"];
    BOOST_TEST(c["status"] == "PASS", id);
    if (c["references"] == "analytic") {
      BOOST_TEST((c["configuration"] == "user" || c["configuration"] == "own (reads no deck)"), id);
    } else {
      BOOST_TEST(c["configuration"] == "paper configuration only", id);
    }
  }
  BOOST_TEST(configuration["verification/wheelset/table1-mass"] == "paper configuration only");
  BOOST_TEST(configuration.size() == 9u);
  for (const char* id : {"verification/track/pinned-pinned", "verification/track/p2-resonance",
                         "verification/track/continuous-limit", "verification/track/modal-truncation",
                         "verification/wheelset/mass-inertia", "verification/wheelset/matrix-structure",
                         "verification/wheelset/energy"}) {
    BOOST_TEST(configuration[id] == "user", id);
  }
  BOOST_TEST(configuration["verification/wheelset/cylinder"] == "own (reads no deck)");

  // The user's configuration reached them: what they measure moved, and the paper case's did not.
  const auto va = measured_values(a), vb = measured_values(b);
  BOOST_REQUIRE(va.size() == vb.size());
  for (const char* q : {"verification/track/pinned-pinned/table1_over_sleeper_antiresonance_Hz",
                        "verification/track/p2-resonance/p2_mid_span_Hz",
                        "verification/wheelset/mass-inertia/fe_mass_kg",
                        "verification/wheelset/mass-inertia/fe_axial_inertia_kg_m2"}) {
    BOOST_TEST(std::abs(vb.at(q) / va.at(q) - 1.0) > 0.01, q << ": " << va.at(q) << " -> " << vb.at(q));
  }
  // Mass scales as 1.02^3 (volume), the axial inertia as 1.02^5.
  BOOST_TEST(vb.at("verification/wheelset/mass-inertia/fe_mass_kg") / va.at("verification/wheelset/mass-inertia/fe_mass_kg") ==
             std::pow(1.02, 3), boost::test_tools::tolerance(1e-6));
  BOOST_TEST(vb.at("verification/wheelset/table1-mass/table1_mass_kg") == va.at("verification/wheelset/table1-mass/table1_mass_kg"));
  const std::string html = slurp(user / "index.html");
  BOOST_TEST(html.find("<b>paper configuration only</b>") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_bad_key_is_bad_input_naming_the_deck_and_the_key) {
  const UserDeck u;
  const fs::path deck = u.dir / "USER.toml";
  std::string out;
  std::ofstream(deck) << "[track]\npad_stiffness_N_per_m = 3e8\npad_stifness_N_per_m = 3e8\n";
  BOOST_TEST(u.bench("--only verification/track/p2-resonance --report '" + (u.dir / "r").string() + "' --deck '" +
                         deck.string() + "'", out) == 2, out);
  BOOST_TEST(out.find(deck.string() + ":3:24: unknown key 'track.pad_stifness_N_per_m' in [track]") != std::string::npos, out);
  BOOST_TEST(!fs::exists(u.dir / "r" / "results.json"));  // rejected before any case ran

  std::ofstream(deck) << "[track]\npad_stiffness_N_per_m = -1\n";
  BOOST_TEST(u.bench("--only verification/track/p2-resonance --report '" + (u.dir / "r").string() + "' --deck '" +
                         deck.string() + "'", out) == 2, out);
  BOOST_TEST(out.find(deck.string() + ":2:25: key 'track.pad_stiffness_N_per_m': expected a number > 0 N/m, got -1") !=
             std::string::npos, out);
}

BOOST_AUTO_TEST_SUITE_END()
