#define BOOST_TEST_MODULE regression_gate
#include <boost/test/unit_test.hpp>

#include "tests/support.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/case.hpp"
#include "reports/regression.hpp"
#include "reports/report.hpp"

using namespace railvv;
namespace fs = std::filesystem;

namespace {

constexpr char kModule[] = "regression_gate";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A repository root of its own: links to the checkout's folders and files, but no build/, so
// that the bench's cache folder (<root>/build/cache) starts empty.
fs::path fresh_root() {
  const fs::path root = test::scratch_dir(kModule) / "root";
  fs::remove_all(root);
  fs::create_directories(root);
  for (const auto& entry : fs::directory_iterator(test::source_dir())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("build", 0) == 0 || name.rfind(".", 0) == 0) continue;
    fs::create_symlink(entry.path(), root / name);
  }
  return root;
}

// `railvv bench --quick ARGS` on `root`; the exit code, the output in `output`.
int quick_bench(const fs::path& root, const std::string& args, std::string& output) {
  const fs::path log = root.parent_path() / "bench.log";
  const std::string cmd = "RAILVV_ROOT='" + root.string() + "' '" + test::railvv_binary() + "' bench --quick " + args +
                          " >'" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  output = slurp(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

// The gate as CI runs it: the quick bench, then the same bench against the first run's
// results.json, on an unchanged repository. The first run computes every cache entry and the
// second reads them, so a cache that gave back other values than it was written from, a timing
// compared, or round-off judged relatively would each show as a regression here.
BOOST_AUTO_TEST_SUITE(gate)

BOOST_AUTO_TEST_CASE(an_unchanged_rerun_has_no_regression) {
  const fs::path root = fresh_root(), first = root.parent_path() / "first", second = root.parent_path() / "second";
  std::string out;
  BOOST_REQUIRE_MESSAGE(quick_bench(root, "--no-figures --report '" + first.string() + "'", out) == 0, out);
  BOOST_REQUIRE(fs::exists(root / "build" / "cache"));
  const int rc = quick_bench(root, "--no-figures --report '" + second.string() + "' --baseline '" +
                                       (first / "results.json").string() + "'", out);
  BOOST_TEST(rc == 0, out);
  const auto results = nlohmann::json::parse(slurp(second / "results.json"));
  BOOST_REQUIRE(results.contains("regression"));
  BOOST_TEST(results["regression"]["changes"].empty(), results["regression"]["changes"].dump(1));
  BOOST_TEST(results["regression"]["removed_cases"].empty());
  BOOST_TEST(results["regression"]["added_cases"].empty());
  BOOST_TEST(out.find(" 0 moved, 0 removed, 0 added; 0 cases removed") != std::string::npos, out);
  // The timings are there to read, not compared.
  BOOST_TEST(out.find("shown, not compared)") != std::string::npos, out);
}

BOOST_AUTO_TEST_SUITE_END()

// What the cases declare where they report: a timing is not compared, a zero in theory is
// compared against its absolute scale, everything else relatively.
BOOST_AUTO_TEST_SUITE(declared_comparison)

// A baseline of one case reporting t (a timing), z (zero in theory, scale 1e-2) and r; the run
// reports them again, moved by the given amounts.
reports::RegressionComparison rerun(double dt, double dz, double dr) {
  const auto result = [](double t, double z, double r) {
    harness::Outcome out;
    out.report_timing("t_s", t, "s");
    out.report_zero_in_theory("z_Hz", z, "Hz", 1e-2);
    out.report("r_Hz", r, "Hz");
    harness::CaseResult c;
    c.id = "verification/t/declared";
    c.reported = out.reported();
    return c;
  };
  reports::Baseline baseline;
  baseline.file = "base.json";
  baseline.cases[result(0, 0, 0).id] = reports::recorded_quantities(result(2.0, 4e-4, 50.0));
  return reports::compare_with_baseline({result(2.0 + dt, 4e-4 + dz, 50.0 + dr)}, baseline, 1e-6,
                                        [](const std::string&) { return true; });
}

BOOST_AUTO_TEST_CASE(a_timing_is_shown_not_compared) {
  const auto cmp = rerun(3.0, 0.0, 0.0);
  BOOST_TEST(cmp.regressions() == 0u);
  BOOST_TEST(cmp.compared_quantities == 2u);
  BOOST_TEST(cmp.timings == 1u);
  BOOST_TEST(cmp.summary().find("(1 timing shown, not compared)") != std::string::npos, cmp.summary());
}

BOOST_AUTO_TEST_CASE(a_zero_in_theory_moves_beyond_its_absolute_scale_only) {
  BOOST_TEST(rerun(0.0, -9e-4, 0.0).regressions() == 0u);  // round-off, 3x the value, far inside 1e-2 Hz
  const auto cmp = rerun(0.0, 2e-2, 0.0);
  BOOST_REQUIRE(cmp.regressions() == 1u);
  BOOST_TEST(cmp.changes[0].quantity() == "z_Hz");
}

BOOST_AUTO_TEST_CASE(any_other_reported_value_is_compared_relatively) {
  const auto cmp = rerun(0.0, 0.0, 1e-3);
  BOOST_REQUIRE(cmp.regressions() == 1u);
  BOOST_TEST(cmp.changes[0].quantity() == "r_Hz");
  BOOST_TEST(rerun(0.0, 0.0, 1e-5).regressions() == 0u);  // 2e-7 relative
}

// The comparison pairs quantities by name: one reported twice is the case's error, not a pair
// of values the comparison would match the wrong way round.
BOOST_AUTO_TEST_CASE(a_quantity_is_reported_once) {
  harness::Outcome out;
  out.report("f_Hz", 1.0, "Hz");
  BOOST_TEST(test::error_of([&] { out.report("f_Hz", 2.0, "Hz"); }).find("'f_Hz' reported twice") != std::string::npos);
  BOOST_TEST(test::error_of([&] { out.report_timing("f_Hz", 2.0, "s"); }).find("reported twice") != std::string::npos);
  BOOST_TEST(test::error_of([&] { out.report_zero_in_theory("g_Hz", 0.0, "Hz", 0.0); }).find("must be positive") !=
             std::string::npos);
  BOOST_TEST(out.reported().size() == 1u);
}

BOOST_AUTO_TEST_SUITE_END()

// summary.md, what CI job summaries show: what fails and the paper's claims with their verdicts
// first, every check after, as index.html orders them.
BOOST_AUTO_TEST_SUITE(summary)

harness::CheckResult check(const std::string& quantity, harness::Status status, double measured) {
  harness::CheckResult k;
  k.quantity = quantity;
  k.unit = "N";
  k.measured = measured;
  k.has_measurement = true;
  k.reference = 100.0;
  k.abs_tol = 1.0;
  k.allowed = 1.0;
  k.deviation = measured - 100.0;
  k.margin = 1.0 - std::abs(k.deviation);
  k.rationale = "why";
  k.provenance = "where";
  k.status = status;
  return k;
}

BOOST_AUTO_TEST_CASE(failing_checks_and_claims_come_first) {
  harness::CaseResult analytic;
  analytic.id = "verification/t/analytic";
  analytic.reference_kind = "analytic";
  analytic.status = harness::Status::fail;
  analytic.checks = {check("passes_N", harness::Status::pass, 100.0), check("fails_N", harness::Status::fail, 105.0)};
  harness::CaseResult paper;
  paper.id = "validation/t/paper";
  paper.kind = harness::CaseKind::validation;
  paper.reference_kind = "paper";
  paper.status = harness::Status::pass;
  paper.checks = {check("claim_N", harness::Status::pass, 100.5)};
  const std::string md = reports::markdown_summary({analytic, paper}, {});

  const auto at = [&](const std::string& text, std::size_t from = 0) { return md.find(text, from); };
  const std::size_t failing = at("## Failing checks (1)"), claims = at("## The paper's claims"),
                    every = at("## Every check");
  BOOST_REQUIRE(failing != std::string::npos);
  BOOST_REQUIRE(claims != std::string::npos);
  BOOST_REQUIRE(every != std::string::npos);
  BOOST_TEST(failing < claims);
  BOOST_TEST(claims < every);
  // The failing check in the first table, and only it.
  BOOST_TEST(at("| verification/t/analytic | fails_N [N] |", failing) < claims);
  BOOST_TEST(at("passes_N", failing) > every);
  // The claim with its verdict (no band computed: the check's status) in the second.
  const std::size_t claim = at("| claim_N [N] | validation/t/paper |", claims);
  BOOST_TEST(claim < every);
  BOOST_TEST(md.substr(claim, md.find('\n', claim) - claim).find("| PASS |") != std::string::npos, md);
  // Every check, the passing ones too, after.
  for (const char* q : {"passes_N", "fails_N", "claim_N"}) BOOST_TEST(at(q, every) != std::string::npos, q);
}

BOOST_AUTO_TEST_CASE(a_run_where_everything_passes_says_so) {
  harness::CaseResult ok;
  ok.id = "verification/t/ok";
  ok.reference_kind = "analytic";
  ok.status = harness::Status::pass;
  ok.checks = {check("x_N", harness::Status::pass, 100.0)};
  const std::string md = reports::markdown_summary({ok}, {});
  BOOST_TEST(md.find("## Failing checks (0)\n\nEvery check passes.") != std::string::npos, md);
  BOOST_TEST(md.find("No case with the paper's references ran in this selection.") != std::string::npos, md);
}

BOOST_AUTO_TEST_SUITE_END()
