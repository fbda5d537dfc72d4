// Bands under uncertainty: the input-range reader (references/validation/input_ranges.csv and its
// errors), the study over a synthetic model (points, bands, swings, a failing point), and the
// claims table that the report reads back.
#define BOOST_TEST_MODULE uncertainty
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "bench/case_result.hpp"
#include "reports/claim_bands.hpp"
#include "support.hpp"
#include "uncertainty/band_study.hpp"
#include "uncertainty/claim_report.hpp"
#include "uncertainty/input_ranges.hpp"

namespace fs = std::filesystem;
using namespace railvv;

namespace {

constexpr char kModule[] = "uncertainty";
using RemoveScratch = test::RemoveScratchAtEnd<kModule>;
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

constexpr char kHeader[] = "key,nominal,low,high,readings,oat_levels,unit,applies_to,why,source\n";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path f = test::scratch_dir(kModule) / name;
  std::ofstream(f) << "# references: paper\n" << kHeader << text;
  return f;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The value of an override as a number (the study's inputs here are all numbers).
double reading(const harness::CaseContext& c, const std::string& key, double nominal) {
  for (const auto& o : c.overrides) {
    if (o.key != key) continue;
    if (const auto* d = std::get_if<double>(&o.value)) return *d;
    return static_cast<double>(std::get<long>(o.value));
  }
  return nominal;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(input_ranges)

BOOST_AUTO_TEST_CASE(shipped_table_reads_and_applies_by_case) {
  const auto inputs = uncertainty::read_input_ranges(test::source_dir() / "references/validation/input_ranges.csv");
  BOOST_TEST(inputs.size() >= 5u);
  const auto tangent = uncertainty::factors_for(inputs, "validation/coupled/wheel-flat-tangent");
  const auto corrugation = uncertainty::factors_for(inputs, "validation/excitation/harmonic-corrugation");
  const auto has = [](const std::vector<uncertainty::Factor>& f, const std::string& key) {
    return std::any_of(f.begin(), f.end(), [&](const uncertainty::Factor& x) { return x.key == key; });
  };
  BOOST_TEST(has(tangent, "excitation.flat_depth_m"));
  BOOST_TEST(has(tangent, "run.start_position_m"));
  BOOST_TEST(!has(corrugation, "excitation.flat_depth_m"));
  BOOST_TEST(has(corrugation, "contact.friction"));
  // The impact position over one bay: at least 12 positions.
  for (const auto& f : tangent) {
    if (f.key == "run.start_position_m") BOOST_TEST(f.levels(2).size() >= 12u);
  }
}

BOOST_AUTO_TEST_CASE(range_and_readings) {
  const auto inputs = uncertainty::read_input_ranges(
      write("good.csv", "a.x_m,1,0.5,1.5,,3,m,validation/*,w,s\nb.model,flexible,,,rigid;flexible,,-,validation/a;validation/b,w,s\n"));
  BOOST_TEST(inputs.size() == 2u);
  const auto levels = inputs[0].factor.levels(5);  // the row's own 3 levels, not the default
  BOOST_TEST(levels.size() == 3u);
  BOOST_TEST(std::get<double>(levels[1]) == 1.0);
  BOOST_TEST(inputs[1].factor.values.size() == 2u);
  BOOST_TEST(std::get<std::string>(inputs[1].factor.values[0]) == "rigid");
  BOOST_TEST(inputs[1].applies("validation/b"));
  BOOST_TEST(!inputs[1].applies("validation/c"));
}

BOOST_AUTO_TEST_CASE(bad_rows_name_file_line_and_column) {
  const auto error = [](const std::string& name, const std::string& row) {
    return test::error_of([&] { uncertainty::read_input_ranges(write(name, row)); });
  };
  const std::string both = error("both.csv", "a.x_m,1,0.5,1.5,1;2,3,m,v/*,w,s\n");
  BOOST_TEST(contains(both, "both.csv:3: column 'readings'"));
  BOOST_TEST(contains(error("order.csv", "a.x_m,1,2,1,,3,m,v/*,w,s\n"), "column 'high': a range needs low < high"));
  BOOST_TEST(contains(error("levels.csv", "a.x_m,1,1,2,,1,m,v/*,w,s\n"), "column 'oat_levels'"));
  BOOST_TEST(contains(error("unit.csv", "a.x_m,1,1,2,,3,Hz,v/*,w,s\n"), "column 'unit': 'a.x_m' is in m"));
  BOOST_TEST(contains(error("twice.csv", "a.x_m,1,1,2,,3,m,v/*,w,s\na.x_m,1,1,2,,3,m,v/*,w,s\n"), "twice.csv:4: column 'key'"));
  BOOST_TEST(contains(error("nocase.csv", "a.x_m,1,1,2,,3,m,,w,s\n"), "column 'applies_to'"));
  BOOST_TEST(contains(error("nosource.csv", "a.x_m,1,1,2,,3,m,v/*,w,\n"), "column 'source'"));
  BOOST_TEST(contains(error("nokey.csv", "nodot,1,1,2,,3,-,v/*,w,s\n"), "column 'key'"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(study)

// A model whose answer is known: q = 10 a + b, with a point failing where b is near its top.
uncertainty::Study linear_study(int threads) {
  uncertainty::StudyOptions o;
  o.factors = {uncertainty::Factor::parse("m.a_m=0:1:3"), uncertainty::Factor::parse("m.b_m=0,2,4")};
  o.lhs_points = 16;
  o.threads = threads;
  o.fixed = {{"m.fixed_m", 1.0, "test"}};
  harness::CaseContext ctx;
  return uncertainty::run_study(ctx, o, [](const harness::CaseContext& c) {
    if (reading(c, "m.fixed_m", 0.0) != 1.0) throw std::runtime_error("fixed override missing");
    const double a = reading(c, "m.a_m", 0.5), b = reading(c, "m.b_m", 1.0);
    if (b > 3.5 && a > 0.9) throw std::runtime_error("diverged");
    return uncertainty::Quantities{{"q", 10.0 * a + b}};
  });
}

BOOST_AUTO_TEST_CASE(points_band_and_swings) {
  const uncertainty::Study s = linear_study(3);
  BOOST_TEST(s.points.size() == 1u + 3u + 3u + 16u);  // nominal, OAT 3 + 3, hypercube
  BOOST_TEST(*s.nominal("q") == 6.0);
  // OAT a = 1, b nominal (1) gives 11; b = 4 at a = 0.5 gives 9; the hypercube's a stays below 1.
  const auto swings = s.swings("q");
  BOOST_TEST(swings.size() == 2u);
  BOOST_TEST(s.factors[swings[0].factor].key == "m.a_m");  // swing 10 against 4
  BOOST_TEST(swings[0].low == 1.0);
  BOOST_TEST(swings[0].high == 11.0);
  BOOST_TEST(swings[1].low == 0.5 * 10.0 + 0.0);
  BOOST_TEST(swings[1].high == 9.0);
  const auto band = s.band("q");
  BOOST_TEST(band->min <= 1.0);
  BOOST_TEST(band->max >= 11.0);
  BOOST_TEST(band->points == static_cast<int>(s.points.size()) - s.failed());
  BOOST_TEST(!s.band("not_a_quantity"));
  // Every point but those that failed gave q; the study is independent of the thread count.
  const uncertainty::Study one = linear_study(1);
  BOOST_TEST(one.failed() == s.failed());
  BOOST_TEST(one.band("q")->min == band->min);
  BOOST_TEST(one.band("q")->max == band->max);
}

BOOST_AUTO_TEST_CASE(failing_point_kept_with_message) {
  uncertainty::StudyOptions o;
  o.factors = {uncertainty::Factor::parse("m.a_m=0,1")};
  o.lhs_points = 0;
  harness::CaseContext ctx;
  const auto s = uncertainty::run_study(ctx, o, [](const harness::CaseContext& c) {
    if (reading(c, "m.a_m", 0.5) == 1.0) throw std::runtime_error("no steady state");
    return uncertainty::Quantities{{"q", 1.0}};
  });
  BOOST_TEST(s.points.size() == 3u);
  BOOST_TEST(s.failed() == 1);
  BOOST_TEST(s.points.back().message == "no steady state");
  BOOST_TEST(s.band("q")->points == 2);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(claims)

BOOST_AUTO_TEST_CASE(inside_check_table_and_verdicts) {
  // The synthetic study: q from 1 to 11 over m.a_m; the paper's values 7 (inside) and 20 (outside).
  std::ofstream(test::scratch_dir(kModule) / "checks.csv")
      << "# references: paper\nquantity,unit,reference,abs_tol,rel_tol,rationale,provenance\n"
         "q,N,7,0.5,,r,p\nq_paper_inside_band,-,1,0,,r,p\nr,N,20,0.5,,r,p\nr_paper_inside_band,-,1,0,,r,p\n";
  const auto checks = references::read_check_table(test::scratch_dir(kModule) / "checks.csv");
  uncertainty::StudyOptions o;
  o.factors = {uncertainty::Factor::parse("m.a_m=0:1:3"), uncertainty::Factor::parse("m.b_m=0,0.1")};
  o.lhs_points = 0;
  harness::CaseContext ctx;
  const auto s = uncertainty::run_study(ctx, o, [](const harness::CaseContext& c) {
    const double a = reading(c, "m.a_m", 0.5), b = reading(c, "m.b_m", 0.0);
    return uncertainty::Quantities{{"q", 1.0 + 10.0 * a + b}, {"r", 1.0 + 10.0 * a + b}};
  });
  harness::Outcome out;
  uncertainty::add_claim_bands(out, s, checks, {"q", "r"});
  double q_inside = -1, r_inside = -1;
  for (const auto& m : out.measurements()) {
    if (m.quantity == "q_paper_inside_band") q_inside = m.value;
    if (m.quantity == "r_paper_inside_band") r_inside = m.value;
  }
  BOOST_TEST(q_inside == 1.0);
  BOOST_TEST(r_inside == 0.0);
  BOOST_TEST(out.figures().size() == 4u);  // a tornado and the dominant input's figure per claim

  harness::CaseResult result;
  result.tables = out.tables();
  const auto q = reports::find_claim_band(result, "q");
  BOOST_REQUIRE(q);
  BOOST_TEST(q->band_min == 1.0);
  BOOST_TEST(q->band_max == 11.0);
  BOOST_TEST(q->paper_inside);
  BOOST_TEST(q->dominant_input == "m.a_m");
  BOOST_TEST(q->explained_by == "m.a_m");  // m.b_m alone moves q by 0.1 around 6
  harness::CheckResult failing;
  failing.status = harness::Status::fail;
  BOOST_TEST(contains(reports::claim_verdict(failing, q), "explained by m.a_m (band "));
  BOOST_TEST(contains(reports::claim_verdict(failing, reports::find_claim_band(result, "r")), "not reachable within the ranges"));
  harness::CheckResult passing;
  passing.status = harness::Status::pass;
  BOOST_TEST(reports::claim_verdict(passing, q) == "met");
  BOOST_TEST(contains(reports::claim_verdict(failing, std::nullopt), "not swept"));
}

BOOST_AUTO_TEST_SUITE_END()
