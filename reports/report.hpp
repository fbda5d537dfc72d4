// The report of a bench run, written into one directory, viewable offline:
//   results.json        every case (the same records as cases/*.json, plus totals, the mode
//                       and the comparison with a baseline); `bench --baseline` reads it back
//   cases/<slug>.json   one per case
//   junit.xml           one <testcase> per check, as GitLab and Jenkins read it; a FAIL is a
//                       <failure> with measured/reference/tolerance, an ERROR an <error>; with a
//                       baseline, one failing `regression/<case id>/<quantity>` per regression
//   summary.md          failing checks, the paper's claims, then every check, in Markdown
//   index.html          first the summary per kind, the regressions, the failing checks and the
//                       paper's claims (one table, linked to the cases' sections and figures);
//                       then the table of every check and each case's section (figures inline
//                       as SVG with a PNG fallback, tables, reported values and notes)
// Figures are drawn beforehand (reports/plot.hpp) into figures/<slug>/.
//
//   reports::RunContext run{summary.duration_s, options.quick, comparison};
//   reports::write_report(results, run, "build/report");
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/case_result.hpp"
#include "bench/external_results.hpp"
#include "reports/regression.hpp"

namespace railvv::reports {

// What the report says about the run beyond its cases' records.
struct RunContext {
  double duration_s = 0.0;
  bool quick = false;                              // the cases ran in their quick mode
  std::optional<RegressionComparison> regression;  // the comparison with a baseline, when given
  std::filesystem::path user_deck;                 // bench --deck USER.toml, when given
  std::size_t runs_computed = 0, runs_shared = 0;  // the bench's memo of runs (bench/run_memo.hpp)
  // bench --results: the external code judged (its manifest) and the selected cases that take no
  // external results (docs/external-results.md#not-applicable)
  std::optional<harness::SystemUnderTest> system_under_test;
  std::vector<std::string> not_applicable;
};

nlohmann::json to_json(const harness::CaseResult& result);
std::string junit_xml(const std::vector<harness::CaseResult>& results, const RunContext& run);
std::string markdown_summary(const std::vector<harness::CaseResult>& results, const RunContext& run);
std::string html_index(const std::vector<harness::CaseResult>& results, const RunContext& run);

void write_report(const std::vector<harness::CaseResult>& results, const RunContext& run,
                  const std::filesystem::path& dir);

}  // namespace railvv::reports
