#define BOOST_TEST_MODULE harness
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "harness/checks.hpp"
#include "harness/runner.hpp"
#include <nlohmann/json.hpp>
#include "references/check_table.hpp"
#include "reports/report.hpp"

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

const char* kHeader = "quantity,unit,reference,abs_tol,rel_tol,rationale,provenance\n";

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
  c.kind = harness::CaseKind::verification;
  c.quick = true;
  c.run = std::move(run);
  return c;
}

harness::RunOptions quiet_options(const ScratchRoot& root) {
  harness::RunOptions o;
  o.source_dir = root.dir;
  o.cache_dir = root.dir / "cache";
  o.progress.quiet = true;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check_tables)

BOOST_AUTO_TEST_CASE(reads_rows_provenance_and_closed_form) {
  ScratchRoot root;
  const auto f = root.write("t.csv", std::string("# Source: a closed form\n# second line\n") + kHeader +
                                         "f_Hz,Hz,closed-form,,0.005,\"mesh converged, 0.1 %\",\"Timoshenko, eq. 3\"\n"
                                         "F_N,N,69570,50,,target,\"Table 2, p. 10\"\n");
  const auto t = references::read_check_table(f);
  BOOST_TEST(t.header_comments.size() == 2u);
  BOOST_TEST(t.header_comments[0] == "Source: a closed form");
  BOOST_REQUIRE(t.rows.size() == 2u);
  BOOST_TEST(t.rows[0].closed_form());
  BOOST_TEST(t.rows[0].rationale == "mesh converged, 0.1 %");
  BOOST_TEST(*t.rows[1].reference == 69570.0);
  BOOST_TEST(t.rows[1].allowed_deviation(69570.0) == 50.0);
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
  const auto f = root.write("t.csv", "quantity,unit,reference,abs_tol,rel_tol,provenance\nq,Hz,1,0.1,,p\n");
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
    BOOST_TEST(m.find(":3:") != std::string::npos);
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
  BOOST_CHECK_THROW(reg.add(make_case("validation/x", run)), std::logic_error);  // kind prefix
  BOOST_CHECK_THROW(reg.add(make_case("verification/X", run)), std::logic_error);
  reg.add(make_case("verification/x", run));
  BOOST_CHECK_THROW(reg.add(make_case("verification/x", run)), std::logic_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command_line)

int run_binary(const std::string& args) {
  const int rc = std::system((std::string(RAILVV_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

BOOST_AUTO_TEST_CASE(exit_codes) {
  BOOST_TEST(run_binary("list") == 0);
  BOOST_TEST(run_binary("bench --only 'no-such-case*' --report " + (test::scratch_dir(kModule) / "none").string()) == 1);
  BOOST_TEST(run_binary("no-such-command") != 0);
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
