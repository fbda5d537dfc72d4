// `railvv list` and `railvv bench`.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <thread>

#include "harness/all_cases.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "harness/runner.hpp"
#include "harness/user_deck.hpp"

namespace railvv::harness {

void add_list_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "List the V&V cases (id, kind, quick, title)");
  auto only = std::make_shared<std::string>();
  cmd->add_option("--only", *only, "Glob over case ids");
  cmd->callback([only] {
    const CaseRegistry registry = all_cases();
    for (const Case* c : registry.select(*only, false)) {
      std::cout << c->id << "  [" << to_string(c->kind()) << (c->quick ? ", quick" : "") << "]  "
                << c->title << "\n";
    }
  });
}

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Run the V&V cases, print the table, write the report; "
                                          "exit 1 when a check fails or a case errors");
  auto opts = std::make_shared<BenchOptions>();
  opts->report_dir = "build/report";
  cmd->add_option("--only", opts->only, "Glob over case ids (e.g. 'verification/track/*')");
  cmd->add_flag("--quick", opts->quick, "Only the quick cases, in their quick mode (CI)");
  cmd->add_option("--jobs", opts->jobs, "Cases run in parallel")
      ->check(CLI::Range(1, 256))
      ->default_val(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--report", opts->report_dir, "Report directory")->default_val("build/report");
  cmd->add_flag("!--no-figures", opts->figures, "Skip drawing figures");
  cmd->add_option("--sweep", opts->sweeps, "A finished sweep's folder (railvv sweep --out): its figures join its case's section")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--consistent-reading", opts->consistent_reading,
                  "A `railvv consistent-reading --out` folder: its table joins its cases' sections (a diagnostic)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--baseline", opts->baseline,
                  "results.json of an earlier run: list the quantities that moved (exit 1 on a regression)");
  cmd->add_option("--deck", opts->user_deck,
                  "Your configuration (a run deck: [track], [wheelset], [contact], [curve], [run], ...): the cases "
                  "with analytic references run on it, those with the paper's on the paper's decks")
      ->check(CLI::ExistingFile);
  cmd->add_option("--results", opts->results_dir,
                  "Another code's results (a folder laid out as `railvv export` requests, with manifest.toml): the "
                  "cases that take them judge them in place of the model's, the others are listed as not applicable")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--regression-tolerance", opts->regression_tolerance,
                  "Relative change beyond which a quantity moved (with --baseline)")
      ->check(CLI::PositiveNumber)
      ->default_val(1e-6);
  cmd->callback([opts] {
    const CaseRegistry registry = all_cases();
    if (registry.select(opts->only, opts->quick).empty()) {
      throw UsageError("--only '" + opts->only + "'" + (opts->quick ? " with --quick" : "") +
                       " matches no case (`railvv list` shows the ids)");
    }
    if (!opts->results_dir.empty()) {
      if (!opts->user_deck.empty()) {
        throw UsageError("--deck with --results: the results were computed on the exported scenarios; export them "
                         "from the configuration wanted instead");
      }
      const auto selected = registry.select(opts->only, opts->quick);
      if (std::none_of(selected.begin(), selected.end(), [](const Case* c) { return bool(c->external_request); })) {
        throw UsageError("--only '" + opts->only + "' matches no case that takes external results (`railvv export` "
                         "lists those it exports)");
      }
    }
    if (opts->report_dir.is_relative()) opts->report_dir = std::filesystem::absolute(opts->report_dir);
    if (!opts->user_deck.empty()) opts->configuration = read_user_deck(opts->user_deck);  // bad input: exit 2
    const BenchSummary summary = run_cases(registry, *opts);
    if (const std::string external = summary.external_text(); !external.empty()) std::cout << external << "\n";
    std::cout << summary.table() << "\n";
    if (const std::string codes = summary.code_to_code_text(); !codes.empty()) std::cout << codes << "\n";
    if (const std::string bands = summary.bands(); !bands.empty()) std::cout << bands << "\n";
    if (summary.regression) std::cout << summary.regression->table() << "\n";
    if (!opts->report_dir.empty()) {
      std::cout << "report: " << (opts->report_dir / "index.html").string() << "\n";
    }
    std::cout << summary.runs_text() << "\n";
    std::cout << summary.totals() << "\n";
    if (summary.exit_code() != 0) throw CLI::RuntimeError(exit_code::check_failed);
  });
}

}  // namespace railvv::harness
