// Runs cases, judges their checks, draws their figures and writes the report.
//
//   BenchOptions opts;                 // defaults: all cases, one job, report in build/report
//   opts.only = "verification/track/*";
//   BenchSummary summary = run_cases(registry, opts);
//   std::cout << summary.table();     // the aligned bench table
//   return summary.exit_code();       // 1 when any check FAILs or ERRORs
//
// A case that throws is an ERROR with its message; the others still run. Cases run on
// `jobs` threads; results keep registration order. The cases of one run share one memo of runs
// (bench/run_memo.hpp): a run two of them ask for with the same deck is computed once.
//
// With `baseline` (an earlier run's results.json) every measured and reported quantity of the
// cases that ran in both is compared with it (reports/regression.hpp); a regression makes the
// exit code 1. A baseline that cannot be read, or that ran in the other quick mode, throws
// reports::BaselineError before any case runs.
//
// With `results_dir` (bench --results) the cases that take external results judge those
// (docs/external-results.md): the manifest and every case's files are read before any case runs,
// an InputError (exit 2) on the first bad one; the others are listed as not applicable. Each
// applicable case's model also runs on the same scenario, and its tables are the reference of the
// code-to-code comparison (bench/code_to_code.hpp), shown beside the verdicts, not part of them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/case_registry.hpp"
#include "bench/external_results.hpp"
#include "bench/case_result.hpp"
#include "harness/progress.hpp"
#include "reports/regression.hpp"

namespace railvv::harness {

// What one bench run selects and where it writes (`railvv bench`, `railvv sweep`); a simulation's
// own run options are simulation::RunOptions ([run] of a deck).
struct BenchOptions {
  std::string only;                  // glob over case ids; empty: all
  bool quick = false;                // only cases marked quick, each in its quick mode
  int jobs = 1;                      // threads
  std::filesystem::path report_dir;  // empty: no report files written
  std::filesystem::path source_dir;  // repository root (references/); empty: deck::source_dir()
  std::filesystem::path cache_dir;   // empty: <source_dir>/build/cache
  bool figures = true;               // draw figures (gnuplot) into the report
  deck::Overrides overrides;         // set over every deck the cases read (railvv sweep)
  std::filesystem::path user_deck;   // bench --deck: the user's configuration file; empty: none
  deck::Overrides configuration;     // that file's values (harness/user_deck.hpp)
  std::vector<std::filesystem::path> sweeps;  // finished sweeps whose figures join their case's section
  std::filesystem::path consistent_reading;   // a `railvv consistent-reading --out` folder: its table joins its cases' sections
  // bench --results: another code's results (docs/external-results.md) judged in place of the
  // model's; the cases that take none are listed as not applicable. Empty: the model's.
  std::filesystem::path results_dir;
  std::filesystem::path baseline;    // results.json of an earlier run to compare with; empty: none
  double regression_tolerance = 1e-6;  // relative (reports/regression.hpp)
  ProgressOptions progress = ProgressOptions::for_stderr();
};

struct BenchSummary {
  std::vector<CaseResult> cases;
  double duration_s = 0.0;
  std::optional<reports::RegressionComparison> regression;  // when run with a baseline
  std::filesystem::path user_deck;                          // bench --deck, when given
  RunMemo::Counts runs;                                     // of the runs the cases shared (bench/run_memo.hpp)
  std::optional<SystemUnderTest> system_under_test;         // bench --results: its manifest
  std::vector<std::string> not_applicable;                  // bench --results: selected cases that take none

  std::size_t count(Status s) const;          // cases with that status
  std::size_t check_count(Status s) const;    // checks with that status
  int exit_code() const;                      // 0 all pass and nothing regressed, 1 otherwise (and when no case ran)
  std::string table() const;                  // aligned: case, quantity, measured, ...
  // Each failing check of a validation case: the model's band under uncertainty, whether the
  // paper's value lies in it, the verdict (reports/claim_bands.hpp); empty when none fails.
  std::string bands() const;
  // "N passed, N failed[; N regressions][; on USER.toml: ...]" closing line
  std::string totals() const;
  // bench --results: the system under test and the cases not applicable to external results
  // (empty otherwise)
  std::string external_text() const;
  // bench --results: the code-to-code comparison with railvv's own results, a row per quantity,
  // and the quantities that differ; not part of the verdicts (empty otherwise)
  std::string code_to_code_text() const;
  // "runs: N computed, N shared": what the cases asked of the memo
  std::string runs_text() const;
};

// The context a case runs in under `options` (paper_only: its references hold for the paper's
// configuration only, so the user's does not reach it).
CaseContext context_for(const Case& c, const BenchOptions& options, bool paper_only);

// Runs one case and judges it (no figures drawn, nothing written); it shares runs with the other
// cases that get the same memo, and takes its results from `route` where set (CaseContext::results).
CaseResult run_case(const Case& c, const BenchOptions& options,
                    const std::function<void(double)>& progress = [](double) {},
                    const std::shared_ptr<RunMemo>& runs = std::make_shared<RunMemo>(),
                    const ResultsRoute& route = {});

BenchSummary run_cases(const CaseRegistry& registry, const BenchOptions& options);

}  // namespace railvv::harness
