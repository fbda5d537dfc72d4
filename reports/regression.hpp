// Regressions against a baseline: what a change moved, not only what passes. A bench run is
// compared, quantity by quantity, with an earlier run's results.json (the baseline):
//
//   const reports::Baseline old = reports::read_baseline("old/results.json");  // BaselineError if malformed
//   old.require_mode(/*quick=*/true);             // a quick run compares only with a quick baseline
//   const auto cmp = reports::compare_with_baseline(results, old, 1e-6,
//                                                   [&](const std::string& id) { return registered(id); });
//   if (cmp.regressions() > 0) ...                // moved or removed quantities, removed cases
//
// What is compared: the measured value of every check and every reported value, of every case that
// ran in both runs. A case of the baseline that this run did not select (`--only`, `--quick`) but
// that the bench still has is not compared and not called removed: it is counted as not run. Only a
// baseline case the bench no longer has is removed. Within a case that ran in both, a quantity of
// the baseline that is gone is removed, one that is new is added.
//
// What is a regression (exit code 1, a JUnit failure): a quantity that moved beyond the tolerance,
// a removed quantity and a removed case, because a check that disappeared can no longer fail and
// is exactly what a reviewer must see. Added quantities and cases are listed but are not
// regressions: nothing was lost.
//
// The comparison rule, for a baseline value a and a current value b:
//
//   moved  <=>  |b - a| > tolerance * max(|a|, |b|, allowed)
//
// Relative to the larger of the two, so that the rule is symmetric (a -> b moves exactly when
// b -> a does) and a value at zero in both never moves while any change away from an exact zero
// does (a deterministic bench reproduces its zeros bitwise). `allowed` is the check's tolerance
// band (the larger of the two runs'; 0 for a reported value): a checked quantity near zero, such
// as a round-off residual of 1e-16 checked against 1e-9, is judged on the scale its check says
// matters, so that round-off noise far inside the band is not a regression while a change that is
// a visible fraction of the band is. A reported value has no such scale and is compared purely
// relatively: reported round-off residuals move on any change of the arithmetic, and a wider
// `--regression-tolerance` is the way to accept that. A non-finite value (null in the JSON)
// moves unless both are non-finite.
//
// What the case declares where it reports a value (bench/case.hpp), this run's declaration
// deciding: a timing (`report_timing`: a wall time, a real-time factor) is never compared, so
// that an unchanged rerun on a busier machine moves nothing; a quantity zero in theory
// (`report_zero_in_theory`: round-off such as a free body's near-zero eigenfrequencies) has not
// moved while |b - a| <= the absolute scale the case argues, whatever the relative change.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/case_result.hpp"
#include "model/io/input_error.hpp"

namespace railvv::reports {

// A baseline that cannot be read or is not a results.json: the message names the file and the
// JSON path of the offending value.
class BaselineError : public InputError {
 public:
  using InputError::InputError;
};

// One compared quantity of a case, as either run recorded it.
struct RecordedQuantity {
  std::string quantity;
  std::string unit;
  bool checked = false;  // a check's measured value; false: a reported value
  double value = 0.0;    // NaN where the run recorded a non-finite value
  double allowed = 0.0;  // the check's tolerance band; 0 for a reported value
  std::string verdict;   // "PASS", "FAIL", "ERROR", or "reported"
  // As this run's case declared it (not in a baseline file): see the header comment.
  bool timing = false;
  double absolute_scale = 0.0;
};

struct Baseline {
  std::filesystem::path file;
  std::optional<bool> quick;  // how the baseline ran; absent in files written before it was recorded
  std::map<std::string, std::vector<RecordedQuantity>> cases;  // by case id

  // Throws BaselineError when the baseline ran in the other mode: quick cases shorten
  // themselves, so a quick and a full run of the same case differ without any change.
  void require_mode(bool quick_run) const;
};

Baseline read_baseline(const std::filesystem::path& results_json);

// The quantities of one case result, in the form a baseline holds them.
std::vector<RecordedQuantity> recorded_quantities(const harness::CaseResult& result);

// The rule of the header comment; `absolute_scale` > 0 for a quantity zero in theory.
bool moved(double baseline, double current, double tolerance, double allowed = 0.0, double absolute_scale = 0.0);

struct QuantityChange {
  enum class Kind { moved, removed, added };
  Kind kind = Kind::moved;
  std::string case_id;
  RecordedQuantity baseline;  // empty (NaN value) for an added quantity
  RecordedQuantity current;   // empty (NaN value) for a removed quantity

  const std::string& quantity() const;
  const std::string& unit() const;
  double relative_change() const;  // (b - a) / max(|a|, |b|); NaN unless both are finite
  std::string test_name() const;   // "regression/<case id>/<quantity>"
};
const char* to_string(QuantityChange::Kind kind);  // "moved", "removed", "added"

struct RegressionComparison {
  std::filesystem::path baseline_file;
  double tolerance = 0.0;
  std::size_t compared_cases = 0;
  std::size_t compared_quantities = 0;
  std::size_t timings = 0;  // timings of the cases compared: shown in the reports, not compared
  std::vector<QuantityChange> changes;     // in the order of this run's cases, then quantities
  std::vector<std::string> removed_cases;  // in the baseline, no longer cases of the bench
  std::vector<std::string> added_cases;    // ran here, not in the baseline
  std::vector<std::string> not_run;        // in the baseline and the bench, not selected by this run

  std::size_t count(QuantityChange::Kind kind) const;
  std::size_t regressions() const;  // moved + removed quantities + removed cases
  std::string summary() const;      // one line: what was compared and what moved
  std::string table() const;        // aligned terminal table of the changes and the cases
};

// `is_case(id)`: whether the bench still has a case of that id (registered, selected or not).
RegressionComparison compare_with_baseline(const std::vector<harness::CaseResult>& current, const Baseline& baseline,
                                           double tolerance, const std::function<bool(const std::string&)>& is_case);

}  // namespace railvv::reports
