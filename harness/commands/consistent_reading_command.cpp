// `railvv consistent-reading`: one point of the input ranges that meets the paper's claims at once,
// or as nearly as they allow (uncertainty/consistent_reading.hpp), over the validation cases run
// as they are (harness::run_case, their own measurements and check tables) on the fast path.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

#include "bench/parallel_for.hpp"
#include "harness/all_cases.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "harness/runner.hpp"
#include "harness/version.hpp"
#include "model/calibration/nlopt_algorithm.hpp"
#include "model/deck/deck.hpp"
#include "model/parsing/name_table.hpp"
#include "uncertainty/consistent_reading_record.hpp"
#include "uncertainty/input_ranges.hpp"

namespace railvv::harness {

namespace {

struct ConsistentReadingArguments {
  uncertainty::ConsistentReadingOptions search;
  std::string local_algorithm;  // a name of calibration::kLocalAlgorithmNames, into search
  std::string cases = "validation/*";
  std::vector<std::string> exclude = {"validation/coupled/calibration"};
  std::string out;
  int jobs = 2;
  std::string cache;  // empty: build/cache of the repository
};

// The cases of the claims, run at one point: each case gets the point's readings of the inputs
// that apply to it (input_ranges.csv's applies_to) and the fast integrator, which also keeps it
// from computing its own band (a case with overrides is a sweep's point: validation/bands.hpp).
class ClaimCases {
 public:
  ClaimCases(std::vector<const Case*> cases, std::vector<uncertainty::InputRange> inputs, BenchOptions base, int jobs)
      : cases_(std::move(cases)), inputs_(std::move(inputs)), base_(std::move(base)), jobs_(std::max(1, jobs)) {}

  std::vector<CaseResult> run(const deck::Overrides& point) const {
    std::vector<CaseResult> results(cases_.size());
    parallel_for(cases_.size(), jobs_, [&](std::size_t i) {
      BenchOptions o = base_;
      o.overrides = {{"run.integrator", std::string("fast"), "consistent reading"}};
      for (const auto& x : point) {
        if (applies(x.key, cases_[i]->id)) o.overrides.push_back(x);
      }
      results[i] = run_case(*cases_[i], o);
    });
    return results;
  }

  // Longest first, so that the threads end together (the random roughness's ten runs take as long
  // as the other cases together).
  void order_by(const std::vector<CaseResult>& nominal) {
    std::vector<std::size_t> k(cases_.size());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = i;
    std::stable_sort(k.begin(), k.end(), [&](std::size_t a, std::size_t b) { return nominal[a].duration_s > nominal[b].duration_s; });
    std::vector<const Case*> sorted;
    for (std::size_t i : k) sorted.push_back(cases_[i]);
    cases_ = std::move(sorted);
  }

 private:
  bool applies(const std::string& key, const std::string& case_id) const {
    for (const auto& in : inputs_) {
      if (in.factor.key == key) return in.applies(case_id);
    }
    return false;
  }

  std::vector<const Case*> cases_;
  std::vector<uncertainty::InputRange> inputs_;
  BenchOptions base_;
  int jobs_;
};

const CheckResult* find_check(const CaseResult& r, const std::string& quantity) {
  for (const CheckResult& c : r.checks) {
    if (c.quantity == quantity) return &c;
  }
  return nullptr;
}

// Every check that the nominal reading measures (PASS or FAIL): those that fail there are the
// claims to meet, those that pass there must not be broken by the reading that meets them.
std::vector<uncertainty::Claim> claims_of(const std::vector<CaseResult>& nominal) {
  std::vector<uncertainty::Claim> claims;
  for (const CaseResult& r : nominal) {
    for (const CheckResult& c : r.checks) {
      if (!c.has_measurement || c.status == Status::error) continue;
      claims.push_back({r.id, c.quantity, c.unit, c.reference, c.allowed, c.status == Status::pass});
    }
  }
  return claims;
}

std::vector<uncertainty::ClaimValue> values_of(const std::vector<uncertainty::Claim>& claims, const std::vector<CaseResult>& results) {
  std::vector<uncertainty::ClaimValue> values;
  for (const uncertainty::Claim& claim : claims) {
    uncertainty::ClaimValue v;
    const auto r = std::find_if(results.begin(), results.end(), [&](const CaseResult& x) { return x.id == claim.case_id; });
    const CheckResult* c = r == results.end() ? nullptr : find_check(*r, claim.quantity);
    if (r != results.end() && !r->error.empty()) {
      v.message = r->error;
    } else if (!c || !c->has_measurement || !std::isfinite(c->measured)) {
      v.message = c ? c->message : "not among the case's checks";
    } else {
      v.measured = true;
      v.value = c->measured;
    }
    values.push_back(std::move(v));
  }
  return values;
}

}  // namespace

void add_consistent_reading_command(CLI::App& app, int argc, char** argv) {
  auto* cmd = app.add_subcommand(
      "consistent-reading",
      "Search the input ranges (references/validation/input_ranges.csv) for one reading that meets the paper's claims at "
      "once (a Latin hypercube, then NLopt); write DIR/consistent_reading.json and .csv. A diagnostic: exit 0 whatever it "
      "finds, 1 when a case fails at the nominal reading, 2 on bad input, 3 on a bad command line");
  auto a = std::make_shared<ConsistentReadingArguments>();
  const uncertainty::ConsistentReadingOptions d;
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->add_option("--jobs", a->jobs, "Cases of one evaluation run in parallel")->check(CLI::Range(1, 256))->default_val(2);
  cmd->add_option("--cases", a->cases, "Glob over the case ids whose measured checks are the claims")->default_val("validation/*");
  cmd->add_option("--exclude", a->exclude, "Case ids left out (the calibration: docs/sweeps-and-bands.md#the-consistent-reading)")
      ->default_str("validation/coupled/calibration");
  cmd->add_option("--lhs-points", a->search.lhs_points, "Points of the first stage's Latin hypercube over every input")
      ->check(CLI::Range(1, 100000))
      ->default_val(d.lhs_points);
  cmd->add_option("--seed", a->search.seed, "Seed of the hypercube")->default_val(d.seed);
  cmd->add_option("--local-algorithm", a->local_algorithm, "NLopt local stage over the ranges")
      ->check(CLI::IsMember(parsing::names_of(calibration::kLocalAlgorithmNames)))
      ->default_val(calibration::nlopt_name(d.local_algorithm));
  cmd->add_option("--local-evaluations", a->search.local_evaluations, "At most this many evaluations in the local stage")
      ->check(CLI::Range(0, 100000))
      ->default_val(d.local_evaluations);
  cmd->add_option("--initial-step", a->search.initial_step, "The local stage's first step, as a fraction of each range")
      ->default_val(d.initial_step);
  cmd->add_option("--x-tolerance", a->search.x_tolerance, "The local stage stops below this fraction of each range")
      ->default_val(d.x_tolerance);
  cmd->add_option("--unmeasured-miss", a->search.unmeasured_miss, "Miss of a claim whose run failed at a point, in tolerances")
      ->default_val(d.unmeasured_miss);
  cmd->add_option("--cache", a->cache, "Precomputation cache folder (default: build/cache of the repository)");
  const std::string line = command_line(argc, argv);
  cmd->callback([a, line] {
    a->search.local_algorithm = *parsing::value_named(calibration::kLocalAlgorithmNames, a->local_algorithm);
    try {
      a->search.validate();
    } catch (const std::invalid_argument& e) {  // names the option's setting
      throw UsageError(e.what());
    }
    const CaseRegistry registry = all_cases();
    std::vector<const Case*> cases;
    for (const Case* c : registry.select(a->cases, false)) {
      if (std::find(a->exclude.begin(), a->exclude.end(), c->id) == a->exclude.end()) cases.push_back(c);
    }
    if (cases.empty()) throw UsageError("--cases '" + a->cases + "': no case left (`railvv list` shows the ids)");
    const auto source = deck::source_dir();
    auto inputs = uncertainty::read_input_ranges(source / "references" / "validation" / "input_ranges.csv");
    std::vector<uncertainty::Factor> factors;
    for (const auto& in : inputs) {
      if (std::any_of(cases.begin(), cases.end(), [&](const Case* c) { return in.applies(c->id); })) factors.push_back(in.factor);
    }
    BenchOptions base;
    base.source_dir = source;
    base.cache_dir = a->cache.empty() ? source / "build" / "cache" : std::filesystem::absolute(a->cache);
    base.figures = false;
    ClaimCases claim_cases(cases, inputs, base, a->jobs);
    std::cerr << "consistent reading over " << cases.size() << " cases, " << factors.size() << " inputs, " << a->jobs << " jobs:\n"
              << a->search.summary();
    const std::vector<CaseResult> nominal = claim_cases.run({});
    for (const CaseResult& r : nominal) {
      if (!r.error.empty()) {
        std::cerr << "railvv: " << r.id << " fails at the nominal reading: " << r.error << "\n";
        throw CLI::RuntimeError(exit_code::check_failed);
      }
    }
    const std::vector<uncertainty::Claim> claims = claims_of(nominal);
    claim_cases.order_by(nominal);
    int evaluation = 0;
    const auto evaluate = [&](const deck::Overrides& point) {
      const auto values = values_of(claims, claim_cases.run(point));
      std::cerr << "consistent reading: evaluation " << ++evaluation << "\n";
      return values;
    };
    const uncertainty::ConsistentReading r =
        uncertainty::search_consistent_reading(factors, claims, a->search, evaluate, values_of(claims, nominal));
    const std::filesystem::path out = std::filesystem::absolute(a->out);
    uncertainty::write_consistent_reading(r, out, {{"command_line", line}, {"model_version", kVersion}, {"jobs", a->jobs}});
    const Table table = uncertainty::consistent_reading_table(r);
    std::vector<std::size_t> width(table.columns.size());
    for (std::size_t k = 0; k < width.size(); ++k) {
      width[k] = table.columns[k].size();
      for (const auto& row : table.rows) width[k] = std::max(width[k], row[k].size());
    }
    const auto print = [&](const std::vector<std::string>& row) {
      for (std::size_t k = 0; k < row.size(); ++k) std::cout << row[k] << std::string(width[k] - row[k].size() + 2, ' ');
      std::cout << "\n";
    };
    print(table.columns);
    for (const auto& row : table.rows) print(row);
    for (const std::string& s : uncertainty::consistent_reading_summary(r)) std::cout << s << "\n";
    std::cout << "consistent reading: " << (out / "consistent_reading.json").string() << "\n";
  });
}

}  // namespace railvv::harness
