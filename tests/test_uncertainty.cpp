// Bands under uncertainty: the input-range reader (references/validation/input_ranges.csv and its
// errors), the study over a synthetic model (points, bands, swings, a failing point), the claims
// table that the report reads back, and the consistent reading's search over an analytic model.
#define BOOST_TEST_MODULE uncertainty
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include "bench/case_result.hpp"
#include "reports/claim_bands.hpp"
#include "reports/plot.hpp"
#include "support.hpp"
#include "uncertainty/band_study.hpp"
#include "uncertainty/claim_report.hpp"
#include "uncertainty/consistent_reading.hpp"
#include "uncertainty/consistent_reading_record.hpp"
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

// A check table for the claims' tests, written to the scratch folder: the header and `rows`.
references::CheckTable synthetic_checks(const std::string& file, const std::string& rows) {
  std::ofstream(test::scratch_dir(kModule) / file)
      << "# references: paper\nquantity,unit,reference,abs_tol,rel_tol,rationale,provenance\n" << rows;
  return references::read_check_table(test::scratch_dir(kModule) / file);
}

// The one-at-a-time study of the claims' tests: each quantity is 1 + 10 m.a_m + m.b_m (nominal
// readings 0.5 and 0) over the factors `specs`.
uncertainty::Study synthetic_study(const std::vector<std::string>& specs, const std::vector<std::string>& quantities) {
  uncertainty::StudyOptions o;
  for (const auto& spec : specs) o.factors.push_back(uncertainty::Factor::parse(spec));
  o.lhs_points = 0;
  harness::CaseContext ctx;
  return uncertainty::run_study(ctx, o, [quantities](const harness::CaseContext& c) {
    const double value = 1.0 + 10.0 * reading(c, "m.a_m", 0.5) + reading(c, "m.b_m", 0.0);
    uncertainty::Quantities q;
    for (const auto& name : quantities) q[name] = value;
    return q;
  });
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
  const auto checks = synthetic_checks("checks.csv", "q,N,7,0.5,,r,p\nq_paper_inside_band,-,1,0,,r,p\n"
                                                     "r,N,20,0.5,,r,p\nr_paper_inside_band,-,1,0,,r,p\n");
  const auto s = synthetic_study({"m.a_m=0:1:3", "m.b_m=0,0.1"}, {"q", "r"});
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

// The tornado reads as one: a horizontal bar per input from the quantity's lowest to its highest
// value over the input's readings, named on the y axis with the input and its readings, the
// largest swing on top, every bar one colour and one key entry, the nominal and the paper's
// values vertical lines.
BOOST_AUTO_TEST_CASE(the_tornado_is_horizontal_bars_largest_swing_on_top) {
  const auto checks = synthetic_checks("tornado.csv", "q,N,7,0.5,,r,p\nq_paper_inside_band,-,1,0,,r,p\n");
  // Listed smaller swing first: the figure, not the order of the inputs, puts m.a_m on top.
  const std::vector<std::string> specs{"m.b_m=0,0.1", "m.a_m=0:1:3"};
  const auto s = synthetic_study(specs, {"q"});
  harness::Outcome out;
  uncertainty::add_claim_bands(out, s, checks, {"q"});
  const auto tornado = std::find_if(out.figures().begin(), out.figures().end(),
                                    [](const harness::Figure& f) { return f.name == "tornado-q"; });
  BOOST_REQUIRE(tornado != out.figures().end());
  const harness::Figure& f = *tornado;
  BOOST_TEST(f.x_label == "q [N]");  // the quantity along x: the bars are horizontal
  BOOST_REQUIRE(f.y_ticks.size() == 2u);
  BOOST_REQUIRE(f.bands.size() == 2u);
  // Ticks and bars top down: m.a_m (swing 10) above m.b_m (swing 0.1).
  BOOST_TEST(f.y_ticks[0].first > f.y_ticks[1].first);
  BOOST_TEST(f.y_ticks[0].second == "m.a_m = " + uncertainty::Factor::parse(specs[1]).spec_text());
  BOOST_TEST(f.y_ticks[1].second == "m.b_m = " + uncertainty::Factor::parse(specs[0]).spec_text());
  const double bar_x[2][2] = {{1.0, 11.0}, {6.0, 6.1}};
  for (std::size_t i = 0; i < 2; ++i) {
    const harness::Band& bar = f.bands[i];
    BOOST_TEST_CONTEXT("bar " << i) {
      BOOST_REQUIRE(bar.x.size() == 2u);
      BOOST_TEST(bar.x[0] == bar_x[i][0], boost::test_tools::tolerance(1e-12));
      BOOST_TEST(bar.x[1] == bar_x[i][1], boost::test_tools::tolerance(1e-12));
      // Constant ends around its tick: a rectangle, not a band over the inputs' ranks.
      BOOST_TEST(bar.lower[0] == bar.lower[1]);
      BOOST_TEST(bar.upper[0] == bar.upper[1]);
      BOOST_TEST(bar.lower[0] < f.y_ticks[i].first);
      BOOST_TEST(bar.upper[0] > f.y_ticks[i].first);
      BOOST_TEST(bar.label == f.bands[0].label);  // one colour, one key entry
    }
  }
  BOOST_REQUIRE(f.series.size() == 2u);
  BOOST_TEST(f.series[0].label == "model, nominal reading");
  BOOST_TEST(f.series[1].label == "paper");
  for (const harness::Series& line : f.series) {
    BOOST_TEST_CONTEXT(line.label) {
      BOOST_REQUIRE(line.x.size() == 2u);
      BOOST_TEST(line.x[0] == line.x[1]);  // vertical
      BOOST_TEST(line.y[0] < f.bands[1].lower[0]);
      BOOST_TEST(line.y[1] > f.bands[0].upper[0]);
    }
  }
  BOOST_TEST(f.series[0].x[0] == 6.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(f.series[1].x[0] == 7.0);
  const auto files = reports::plot_figure(f, test::scratch_dir(kModule) / "figures");
  BOOST_REQUIRE(files.size() == 2u);
  BOOST_TEST(std::filesystem::file_size(files[0]) > 0u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(consistent_reading)

namespace {

double number_of(const deck::Overrides& point, const std::string& key) {
  for (const auto& o : point) {
    if (o.key == key) return std::get<double>(o.value);
  }
  throw std::logic_error("no " + key);
}

std::string string_of(const deck::Overrides& point, const std::string& key) {
  for (const auto& o : point) {
    if (o.key == key) return std::get<std::string>(o.value);
  }
  throw std::logic_error("no " + key);
}

// An analytic model of two ranges and one reading: claims a = x + y (paper 1 +- 0.05) and
// b = x - y (paper 0.2 +- 0.05) are met together only near x = 0.6, y = 0.4, and the claim c only
// with form = "good" (1 against -20; paper 1 +- 1, so that the wrong reading misses by 20). The
// model does not run for x > 0.95 (every claim unmeasured there). The nominal reading is far off.
const std::vector<uncertainty::Claim> kClaims{{"m/case", "a", "-", 1.0, 0.05, false},
                                              {"m/case", "b", "-", 0.2, 0.05, false},
                                              {"m/case", "c", "-", 1.0, 1.0, true}};
const std::vector<uncertainty::Factor> kFactors{uncertainty::Factor::parse("m.x_m=0:1"), uncertainty::Factor::parse("m.y_m=-1:2"),
                                                uncertainty::Factor::parse("m.form=bad,good")};

struct Model {
  int calls = 0;
  std::vector<uncertainty::ClaimValue> operator()(const deck::Overrides& point) {
    ++calls;
    const double x = number_of(point, "m.x_m"), y = number_of(point, "m.y_m");
    if (x > 0.95) return std::vector<uncertainty::ClaimValue>(3, {false, 0.0, "no steady state"});
    return {{true, x + y, ""}, {true, x - y, ""}, {true, string_of(point, "m.form") == "good" ? 1.0 : -20.0, ""}};
  }
};

const std::vector<uncertainty::ClaimValue> kNominal{{true, 3.0, ""}, {true, 0.5, ""}, {true, 1.0, ""}};

}  // namespace

BOOST_AUTO_TEST_CASE(miss_in_tolerances) {
  const uncertainty::Claim c{"m/case", "q", "N", 10.0, 2.0, false};
  BOOST_TEST(c.miss(11.5) == 0.0);
  BOOST_TEST(c.miss(8.0) == 0.0);  // on the edge: met, as the check passes there
  BOOST_TEST(c.miss(14.0) == 1.0);
  BOOST_TEST(c.miss(4.0) == 2.0);
  const uncertainty::Claim yes_no{"m/case", "q", "-", 1.0, 0.0, false};
  BOOST_TEST(yes_no.miss(1.0) == 0.0);
  BOOST_TEST(yes_no.miss(0.0) == 1.0);
}

BOOST_DATA_TEST_CASE(finds_the_reading_that_meets_every_claim, boost::unit_test::data::make({"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX"}), algorithm) {
  uncertainty::ConsistentReadingOptions o;
  o.lhs_points = 8;
  o.local_evaluations = 60;
  o.local_algorithm = parsing::value_named(calibration::kLocalAlgorithmNames, algorithm).value();
  Model model;
  const auto r = uncertainty::search_consistent_reading(kFactors, kClaims, o, std::ref(model), kNominal);
  // The nominal values are recorded, not recomputed: a = 3 misses by 2 / 0.05 - 1 = 39, b = 0.5 by 5.
  BOOST_TEST(r.nominal().objective == 44.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.nominal().met() == 1);
  BOOST_TEST(model.calls == static_cast<int>(r.evaluations.size()) - 1);
  BOOST_TEST(model.calls <= o.lhs_points + o.local_evaluations);
  // NLopt's start, the hypercube's best point, is not run again (its scaled copy differs by rounding only;
  // COBYLA starts there, BOBYQA moves a start nearer a bound than its first step).
  std::size_t best_lhs = 1;
  for (std::size_t i = 1; i < r.evaluations.size(); ++i) {
    if (r.evaluations[i].stage == uncertainty::ReadingEvaluation::Stage::lhs && r.evaluations[i].objective < r.evaluations[best_lhs].objective) best_lhs = i;
  }
  for (const auto& e : r.evaluations) {
    if (e.stage != uncertainty::ReadingEvaluation::Stage::local) continue;
    BOOST_TEST((std::abs(number_of(e.point, "m.x_m") - number_of(r.evaluations[best_lhs].point, "m.x_m")) > 1e-9 ||
                std::abs(number_of(e.point, "m.y_m") - number_of(r.evaluations[best_lhs].point, "m.y_m")) > 1e-9));
  }
  const auto& b = r.best();
  BOOST_TEST(b.objective == 0.0);
  BOOST_TEST(b.met() == 3);
  BOOST_TEST(uncertainty::to_string(b.stage) == std::string("local"));
  BOOST_TEST(string_of(b.point, "m.form") == "good");
  const double x = number_of(b.point, "m.x_m"), y = number_of(b.point, "m.y_m");
  BOOST_TEST(std::abs(x + y - 1.0) <= 0.05);
  BOOST_TEST(std::abs(x - y - 0.2) <= 0.05);
  // It stopped at the first point that met every claim.
  BOOST_TEST(r.local_result == "STOPVAL_REACHED");
  BOOST_TEST(r.best_index == r.evaluations.size() - 1);
  // The local stage kept the hypercube's best reading and moved only the ranges, within them.
  int lhs = 0;
  for (const auto& e : r.evaluations) {
    lhs += e.stage == uncertainty::ReadingEvaluation::Stage::lhs;
    if (e.stage != uncertainty::ReadingEvaluation::Stage::local) continue;
    BOOST_TEST(string_of(e.point, "m.form") == "good");
    BOOST_TEST((number_of(e.point, "m.y_m") >= -1.0 && number_of(e.point, "m.y_m") <= 2.0));
  }
  BOOST_TEST(lhs == o.lhs_points);
}

BOOST_AUTO_TEST_CASE(unmeasured_claims_and_the_hypercube_alone) {
  uncertainty::ConsistentReadingOptions o;
  o.lhs_points = 40;
  o.local_algorithm = calibration::LocalAlgorithm::none;
  Model model;
  const auto r = uncertainty::search_consistent_reading(kFactors, kClaims, o, std::ref(model), kNominal);
  BOOST_TEST(r.evaluations.size() == 41u);
  BOOST_TEST(contains(r.local_result, "not run"));
  int unmeasured = 0;
  for (const auto& e : r.evaluations) {
    if (e.values[0].measured) continue;
    ++unmeasured;
    BOOST_TEST(e.objective == 3 * o.unmeasured_miss);
    BOOST_TEST(e.met() == 0);
  }
  BOOST_TEST(unmeasured == 2);  // x in the strata above 0.95: two of 40
  BOOST_TEST(r.best().objective > 0.0);  // a hypercube alone does not meet claims this narrow
  // The same seed gives the same points.
  Model again;
  const auto r2 = uncertainty::search_consistent_reading(kFactors, kClaims, o, std::ref(again), kNominal);
  BOOST_TEST(r2.best_index == r.best_index);
  BOOST_TEST(r2.best().objective == r.best().objective);
}

BOOST_AUTO_TEST_CASE(bad_options_and_a_failing_evaluator) {
  Model model;
  uncertainty::ConsistentReadingOptions o;
  o.initial_step = 0.0;
  BOOST_CHECK_EXCEPTION(uncertainty::search_consistent_reading(kFactors, kClaims, o, std::ref(model), kNominal),
                        std::invalid_argument, [](const std::exception& e) { return contains(e.what(), "initial_step"); });
  o = {};
  BOOST_CHECK_THROW(uncertainty::search_consistent_reading(kFactors, {}, o, std::ref(model), {}), std::invalid_argument);
  BOOST_TEST(model.calls == 0);
  // An evaluator that throws in the local stage: its message comes through NLopt.
  o.lhs_points = 2;
  int calls = 0;
  const auto throwing = [&](const deck::Overrides& p) {
    if (++calls > 2) throw std::runtime_error("the model broke");
    return model(p);
  };
  BOOST_CHECK_EXCEPTION(uncertainty::search_consistent_reading(kFactors, kClaims, o, throwing, kNominal), std::runtime_error,
                        [](const std::exception& e) { return contains(e.what(), "the model broke"); });
}

BOOST_AUTO_TEST_CASE(record_round_trip) {
  uncertainty::ConsistentReadingOptions o;
  o.lhs_points = 8;
  o.local_evaluations = 60;
  Model model;
  const auto r = uncertainty::search_consistent_reading(kFactors, kClaims, o, std::ref(model), kNominal);
  const fs::path dir = test::scratch_dir(kModule) / "consistent";
  uncertainty::write_consistent_reading(r, dir, {{"command_line", "test"}});
  const auto record = uncertainty::read_consistent_reading(dir);
  BOOST_TEST(record.table.name == uncertainty::kConsistentReadingTable);
  BOOST_TEST(record.table.rows.size() == 3u);
  BOOST_TEST(record.table.rows[0][9] == "met");
  BOOST_TEST(record.case_ids == std::vector<std::string>{"m/case"});
  BOOST_TEST(contains(record.summary.at(2), "Claims met: 3 of 3 at the point (2 of the 2 that fail at the nominal reading"));
  BOOST_TEST(fs::is_regular_file(dir / "consistent_reading.csv"));
  // Into the report: the rows of each case go to that case's section, with the summary as notes.
  std::vector<harness::CaseResult> results(2);
  results[0].id = "other/case";
  results[1].id = "m/case";
  BOOST_TEST(uncertainty::attach_consistent_reading(results, record).empty());
  BOOST_TEST(results[0].tables.empty());
  BOOST_REQUIRE(results[1].tables.size() == 1u);
  BOOST_TEST(results[1].tables[0].rows.size() == 3u);
  BOOST_TEST(results[1].notes.size() == record.summary.size());
  std::vector<harness::CaseResult> unrelated(1);
  unrelated[0].id = "other/case";
  BOOST_TEST(uncertainty::attach_consistent_reading(unrelated, record).size() == 1u);
  BOOST_CHECK_EXCEPTION(uncertainty::read_consistent_reading(dir / "nothing"), std::runtime_error,
                        [](const std::exception& e) { return contains(e.what(), "consistent_reading.json: not found"); });
}

BOOST_AUTO_TEST_SUITE_END()

// The command's bad input, refused before any case runs: a bad command line exits 3 naming the
// option, a missing file 2 naming it.
BOOST_AUTO_TEST_SUITE(consistent_reading_command)

namespace {

std::pair<int, std::string> run_railvv(const std::string& args) {
  const fs::path err = test::scratch_dir(kModule) / "stderr.txt";
  const int rc = std::system((test::railvv_binary() + " " + args + " >/dev/null 2>" + err.string()).c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str()};
}

}  // namespace

BOOST_AUTO_TEST_CASE(bad_input) {
  const std::string out = " --out " + (test::scratch_dir(kModule) / "cr").string();
  auto [rc, err] = run_railvv("consistent-reading" + out + " --cases 'nothing/*'");
  BOOST_TEST(rc == 3);
  BOOST_TEST(contains(err, "--cases 'nothing/*': no case left"));
  std::tie(rc, err) = run_railvv("consistent-reading" + out + " --initial-step 0");
  BOOST_TEST(rc == 3);
  BOOST_TEST(contains(err, "initial_step"));
  std::tie(rc, err) = run_railvv("consistent-reading" + out + " --local-algorithm GN_DIRECT");
  BOOST_TEST(rc == 3);
  BOOST_TEST(contains(err, "--local-algorithm"));
  BOOST_TEST(contains(err, "LN_COBYLA"));  // the valid names, from the one table
  // bench --consistent-reading on a folder without a record: refused before any case runs.
  std::tie(rc, err) = run_railvv("bench --only 'verification/contact/hertz' --no-figures --report " +
                                 (test::scratch_dir(kModule) / "report").string() + " --consistent-reading " +
                                 test::scratch_dir(kModule).string());
  BOOST_TEST(rc == 2);
  BOOST_TEST(contains(err, "consistent_reading.json: not found"));
}

BOOST_AUTO_TEST_SUITE_END()
