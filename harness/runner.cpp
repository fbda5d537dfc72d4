#include "harness/runner.hpp"

#include "bench/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "bench/checks.hpp"
#include "bench/code_to_code.hpp"
#include "bench/external_results.hpp"
#include "harness/sweep/sweep_report.hpp"
#include "model/deck/deck.hpp"
#include "references/check_table.hpp"
#include "reports/claim_bands.hpp"
#include "bench/number_format.hpp"
#include "reports/plot.hpp"
#include "reports/report.hpp"
#include "uncertainty/consistent_reading_record.hpp"

namespace railvv::harness {

namespace {

std::filesystem::path source_dir_of(const BenchOptions& o) {
  return o.source_dir.empty() ? deck::source_dir() : o.source_dir;
}

std::filesystem::path cache_dir_of(const BenchOptions& o) {
  return o.cache_dir.empty() ? source_dir_of(o) / "build" / "cache" : o.cache_dir;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Draws every figure of a case into <report>/figures/<slug>/; a figure that cannot be drawn
// makes the case an ERROR (a report with a missing figure would mislead).
void draw_figures(CaseResult& r, const std::vector<Figure>& figures, const BenchOptions& o) {
  const auto dir = o.report_dir / "figures" / slug(r.id);
  for (const auto& f : figures) {
    try {
      for (const auto& file : reports::plot_figure(f, dir)) {
        r.figure_files.push_back(std::filesystem::relative(file, o.report_dir).string());
      }
    } catch (const std::exception& e) {
      r.status = Status::error;
      r.error += (r.error.empty() ? "" : "; ") + std::string("figure '") + f.name + "': " + e.what();
    }
  }
}

// Rows as aligned columns, the numeric ones (`right`) right-aligned, the last column unpadded.
std::string aligned_text(const std::vector<std::vector<std::string>>& rows, const std::vector<std::size_t>& right) {
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  std::ostringstream s;
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const bool numeric = std::find(right.begin(), right.end(), i) != right.end();
      s << (numeric ? std::right : std::left) << std::setw(static_cast<int>(i + 1 < r.size() ? width[i] : 0))
        << r[i] << (i + 1 < r.size() ? "  " : "");
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace

CaseContext context_for(const Case& c, const BenchOptions& o, bool paper_only) {
  CaseContext ctx;
  ctx.source_dir = source_dir_of(o);
  ctx.cache_dir = cache_dir_of(o);
  ctx.quick = o.quick;
  ctx.overrides = o.overrides;
  if (!paper_only) ctx.configuration = o.configuration;
  ctx.declared_decks = c.decks;
  return ctx;
}

CaseResult run_case(const Case& c, const BenchOptions& o, const std::function<void(double)>& progress,
                    const std::shared_ptr<RunMemo>& runs, const ResultsRoute& route) {
  CaseResult r;
  r.id = c.id;
  r.title = c.title;
  r.kind = c.kind();
  const auto t0 = std::chrono::steady_clock::now();
  const auto source = source_dir_of(o);
  r.reference_file = "references/" + c.id + ".csv";
  try {
    const auto table = references::read_check_table(source / r.reference_file);
    r.reference_header = table.header_comments;
    r.reference_kind = references::to_string(table.kind);
    // Published or measured numbers hold for the configuration they came from only.
    const bool paper_only = table.kind != references::ReferenceKind::analytic;
    CaseContext ctx = context_for(c, o, paper_only);
    ctx.progress = progress;
    ctx.runs = runs;
    ctx.results_route = route;
    std::filesystem::create_directories(ctx.cache_dir);
    const Outcome outcome = c.run(ctx);
    r.decks_read = *ctx.decks_read;
    if (!o.user_deck.empty()) {
      r.configuration = paper_only ? Configuration::paper_only : r.decks_read > 0 ? Configuration::user : Configuration::own;
      r.kept_keys = ctx.kept_keys->sorted();
    }
    r.checks = evaluate_checks(table, outcome);
    r.status = overall_status(r.checks);
    if (route.supplied && route.kept && !route.kept->empty()) {
      r.code_to_code = compare_codes(c.external_request(ctx), *route.supplied, *route.kept);
    }
    r.reported = outcome.reported();
    r.tables = outcome.tables();
    r.notes = outcome.notes();
    if (!r.kept_keys.empty()) {
      std::string keys;
      for (const auto& k : r.kept_keys) keys += (keys.empty() ? "" : ", ") + k;
      r.notes.push_back("The case's own decks set " + keys + " for what it checks, so " + o.user_deck.filename().string() +
                        "'s values of these keys do not reach it.");
    }
    if (o.figures && !o.report_dir.empty()) draw_figures(r, outcome.figures(), o);
  } catch (const std::exception& e) {
    r.status = Status::error;
    r.error = e.what();
  }
  r.duration_s = seconds_since(t0);
  return r;
}

BenchSummary run_cases(const CaseRegistry& registry, const BenchOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<reports::Baseline> baseline;
  if (!o.baseline.empty()) {
    baseline = reports::read_baseline(o.baseline);
    baseline->require_mode(o.quick);
  }
  std::optional<uncertainty::ConsistentReadingRecord> consistent;
  if (!o.consistent_reading.empty()) consistent = uncertainty::read_consistent_reading(o.consistent_reading);
  std::vector<const Case*> selected = registry.select(o.only, o.quick);
  BenchSummary summary;
  std::vector<ResultsRoute> routes(selected.size());
  if (!o.results_dir.empty()) {
    // Every results file is read before any case runs: a bad one stops the bench (exit 2), so
    // that nothing is judged on half of what the external code supplied.
    summary.system_under_test = read_manifest(o.results_dir);
    std::vector<const Case*> applicable;
    routes.clear();
    for (const Case* c : selected) {
      if (!c->external_request) {
        summary.not_applicable.push_back(c->id);
        continue;
      }
      const ResultsRequest request = c->external_request(context_for(*c, o, false));
      // railvv's model runs beside them as the reference solution of the code-to-code comparison.
      routes.push_back({std::make_shared<const ResultTables>(read_results(o.results_dir / c->id, request)),
                        std::make_shared<ResultTables>()});
      applicable.push_back(c);
    }
    selected = std::move(applicable);
  }
  summary.cases.resize(selected.size());
  Progress progress(selected.size(), o.progress);
  const auto runs = std::make_shared<RunMemo>();
  parallel_for(selected.size(), o.jobs, [&](std::size_t i) {
    const Case& c = *selected[i];
    progress.started(c.id);
    summary.cases[i] = run_case(c, o, [&](double f) { progress.advanced(c.id, f); }, runs, routes[i]);
    progress.finished(c.id, to_string(summary.cases[i].status));
  });
  summary.duration_s = seconds_since(t0);
  summary.user_deck = o.user_deck;
  summary.runs = runs->counts();
  if (baseline) {
    const auto& all = registry.cases();
    summary.regression = reports::compare_with_baseline(
        summary.cases, *baseline, o.regression_tolerance, [&](const std::string& id) {
          return std::any_of(all.begin(), all.end(), [&](const Case& c) { return c.id == id; });
        });
  }
  if (consistent) {
    for (const std::string& line : uncertainty::attach_consistent_reading(summary.cases, *consistent)) std::cerr << "bench: " << line << "\n";
  }
  if (!o.report_dir.empty()) {
    for (const std::string& line : sweep::attach_sweep_figures(summary.cases, o.sweeps, o.report_dir)) {
      std::cerr << "bench: " << line << "\n";
    }
    reports::write_report(summary.cases,
                          {summary.duration_s, o.quick, summary.regression, o.user_deck, summary.runs.computed,
                           summary.runs.shared, summary.system_under_test, summary.not_applicable},
                          o.report_dir);
  }
  return summary;
}

std::size_t BenchSummary::count(Status s) const {
  std::size_t n = 0;
  for (const auto& c : cases) n += c.status == s;
  return n;
}

std::size_t BenchSummary::check_count(Status s) const {
  std::size_t n = 0;
  for (const auto& c : cases) {
    for (const auto& k : c.checks) n += k.status == s;
  }
  return n;
}

std::string BenchSummary::external_text() const {
  if (!system_under_test) return "";
  std::string s = "system under test: " + system_under_test->summary() + "\n";
  if (!system_under_test->notes.empty()) s += "  " + system_under_test->notes + "\n";
  s += "not applicable to external results (not run, not failed):";
  for (const std::string& id : not_applicable) s += "\n  " + id;
  return s + (not_applicable.empty() ? " none\n" : "\n");
}

std::string BenchSummary::code_to_code_text() const {
  if (!system_under_test) return "";
  std::vector<std::vector<std::string>> rows{{"case", "quantity", system_under_test->code + " (supplied)", "railvv", "tolerance", "margin", "code to code"}};
  std::vector<std::string> differing;
  for (const auto& c : cases) {
    for (const auto& k : c.code_to_code) {
      const bool judged = k.status != Status::error;
      rows.push_back({c.id, k.quantity + " [" + k.unit + "]", format_number(k.measured), format_number(k.reference),
                      k.tolerance_text(), judged && std::isfinite(k.margin) ? format_fixed(100.0 * k.margin, 0) + " %" : "-",
                      std::string(agreement_text(k)) + (k.message.empty() ? "" : ": " + k.message)});
      if (k.status != Status::pass) differing.push_back(c.id + ": " + k.quantity);
    }
  }
  std::ostringstream s;
  s << "code-to-code comparison with railvv's own results on the same scenarios (not part of the verdicts):\n"
    << aligned_text(rows, {2, 3, 5}) << "code to code: " << rows.size() - 1 - differing.size() << " of " << rows.size() - 1 << " quantities agree with railvv";
  for (std::size_t i = 0; i < differing.size(); ++i) s << (i ? ", " : "; differ: ") << differing[i];
  return s.str() + "\n";
}

int BenchSummary::exit_code() const {
  const bool regressed = regression && regression->regressions() > 0;
  return cases.empty() || count(Status::pass) != cases.size() || regressed ? 1 : 0;
}

std::string BenchSummary::table() const {
  const bool user = !user_deck.empty();
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"case", "quantity", "measured", "reference", "tolerance", "margin", "references", "status"});
  if (user) rows.back().insert(rows.back().end() - 1, "configuration");
  for (const auto& c : cases) {
    auto add = [&](std::vector<std::string> row) {
      row.insert(row.end() - 1, c.reference_kind.empty() ? "-" : c.reference_kind);
      if (user) row.insert(row.end() - 1, to_string(c.configuration));
      rows.push_back(std::move(row));
    };
    if (!c.error.empty()) add({c.id, "-", "-", "-", "-", "-", "ERROR: " + c.error});
    for (const auto& k : c.checks) {
      const bool judged = k.status != Status::error;
      add({c.id, k.quantity + (k.unit.empty() ? "" : " [" + k.unit + "]"), format_number(k.measured),
           judged ? format_number(k.reference) : "-", k.tolerance_text(),
           judged && std::isfinite(k.margin) ? format_fixed(100.0 * k.margin, 0) + " %" : "-",
           std::string(to_string(k.status)) + (k.message.empty() ? "" : ": " + k.message)});
    }
  }
  return aligned_text(rows, {2, 3, 5});  // measured, reference, margin
}

std::string BenchSummary::bands() const {
  std::vector<std::array<std::string, 6>> rows;
  rows.push_back({"case", "failing check", "model (nominal)", "paper", "band under uncertainty", "paper inside / verdict"});
  for (const auto& c : cases) {
    if (c.kind != CaseKind::validation) continue;
    for (const auto& k : c.checks) {
      if (k.status == Status::pass) continue;
      const auto band = reports::find_claim_band(c, k.quantity);
      if (!band && k.quantity.ends_with("_paper_inside_band")) continue;  // shown with its claim
      rows.push_back({c.id, k.quantity, format_number(k.measured), k.status != Status::error ? format_number(k.reference) : "-",
                      band ? band->band_text() : "not swept",
                      band ? std::string(band->paper_inside ? "yes: " : "no: ") + reports::claim_verdict(k, band) : "-"});
    }
  }
  if (rows.size() == 1) return "";
  std::array<std::size_t, 6> width{};
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  std::ostringstream s;
  s << "bands under uncertainty of the failing validation checks (the model's range over "
       "references/validation/input_ranges.csv, not a tolerance):\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const bool right = i == 2 || i == 3;
      s << (right ? std::right : std::left) << std::setw(static_cast<int>(i + 1 < r.size() ? width[i] : 0)) << r[i]
        << (i + 1 < r.size() ? "  " : "");
    }
    s << "\n";
  }
  return s.str();
}

std::string BenchSummary::runs_text() const {
  return "runs: " + std::to_string(runs.computed) + " computed, " + std::to_string(runs.shared) + " shared";
}

std::string BenchSummary::totals() const {
  std::ostringstream s;
  s << "bench: " << count(Status::pass) << " passed, "
    << count(Status::fail) + count(Status::error) << " failed";
  if (regression) s << "; " << regression->regressions() << " regressions against the baseline";
  if (system_under_test) s << "; on " << system_under_test->code << "'s results, " << not_applicable.size() << " not applicable";
  if (!user_deck.empty()) {
    std::size_t n[4] = {};
    for (const auto& c : cases) ++n[static_cast<int>(c.configuration)];
    const std::size_t user = n[static_cast<int>(Configuration::user)];
    s << "; on " << user_deck.filename().string() << ": " << user << (user == 1 ? " case" : " cases")
      << " on the user's configuration, " << n[static_cast<int>(Configuration::paper_only)]
      << " paper configuration only, " << n[static_cast<int>(Configuration::own)] << " on their own (read no deck)";
  }
  return s.str();
}

}  // namespace railvv::harness
