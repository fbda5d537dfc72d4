// The consistent reading: one point in the ranges of the inputs the paper leaves open
// (references/validation/input_ranges.csv) at which the model meets as many of the paper's claims
// at once as the ranges allow, searched by minimising the sum of each claim's miss in units of
// its tolerance (a claim met adds 0). A diagnostic, never a new default
// (docs/sweeps-and-bands.md#the-consistent-reading); `railvv consistent-reading` runs it over the validation cases.
//
//   uncertainty::ConsistentReadingOptions o;  // documented defaults; o.summary() prints them
//   const uncertainty::ConsistentReading r = uncertainty::search_consistent_reading(
//       factors, claims, o, [&](const deck::Overrides& point) { return values_of_claims_at(point); },
//       nominal_values);
//   r.best().objective;  r.best().met();  r.evaluations.size();
//
// The search, in two stages, each bounded in evaluations:
//   lhs    a Latin hypercube of `lhs_points` over every factor (uncertainty/design.hpp, seeded):
//          the discrete readings (flat_form, penetration, table1_values, spectrum, modal_damping,
//          max_frequency_Hz, amplitude) are too many to enumerate (2 x 2 x 2 x 2 x 3 x 4 x 2 = 384
//          combinations, each an evaluation of every claim), so they are fixed at the best point
//          of the hypercube, which visits each reading of each in equal shares;
//   local  NLopt's derivative-free bound-constrained local search (LN_BOBYQA by default;
//          model/calibration/nlopt_algorithm.hpp names the others) over
//          the ranges (flat depth, bay position, friction), each scaled onto [0, 1], from the
//          hypercube's best point, at most `local_evaluations` evaluations.
// The answer is the best point of both stages. A claim the evaluator could not measure at a
// point (its run threw: no steady state at a low friction) adds `unmeasured_miss`, so that the
// search is steered away from where the model does not run, and the objective stays finite for
// NLopt. The evaluator is called from one thread, one point at a time (it may run its own
// cases on threads); the local stage's start, the hypercube's best point, is not run again.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/calibration/nlopt_algorithm.hpp"
#include "model/deck/deck.hpp"
#include "uncertainty/design.hpp"

namespace railvv::uncertainty {

// One claim of the paper: a checked quantity of a case, with the check row's reference and the
// deviation it allows (max(abs_tol, rel_tol |reference|), references/check_table.hpp).
struct Claim {
  std::string case_id;
  std::string quantity;
  std::string unit;
  double reference = 0.0;
  double allowed = 0.0;
  bool met_at_nominal = false;  // its check passed at the nominal reading

  // How far the value misses the claim, in units of `allowed`: 0 when |value - reference| <=
  // allowed, else |value - reference| / allowed - 1. A claim with no tolerance (a yes/no claim,
  // reference 1, tolerance 0) has no scale but met or not: it misses by 1 when not met.
  double miss(double value) const;
};

// A claim's value at a point; `measured` false (with the reason) when its run failed.
struct ClaimValue {
  bool measured = false;
  double value = 0.0;
  std::string message;
};

// The claims' values at a point (deck overrides, one per factor; none at the nominal reading),
// in the order of the claims.
using ClaimEvaluator = std::function<std::vector<ClaimValue>(const deck::Overrides& point)>;

struct ConsistentReadingOptions {
  int lhs_points = 16;                       // the first stage's Latin hypercube
  std::uint64_t seed = 1;                    // of the hypercube
  calibration::LocalAlgorithm local_algorithm = calibration::LocalAlgorithm::bobyqa;  // none: the hypercube alone
  int local_evaluations = 24;                // the most the local stage may spend
  double initial_step = 0.25;                // of each range: the local stage's first step
  double x_tolerance = 0.01;                 // of each range: the local stage stops below it
  double unmeasured_miss = 10.0;             // a claim not measured at a point, in tolerances

  void validate() const;        // std::invalid_argument naming the option and what it expects
  std::string summary() const;  // one line per option with its value
};

struct ReadingEvaluation {
  enum class Stage { nominal, lhs, local };
  Stage stage = Stage::nominal;
  deck::Overrides point;
  std::vector<ClaimValue> values;  // per claim
  std::vector<double> misses;      // per claim, in tolerances (unmeasured_miss when not measured)
  double objective = 0.0;          // the sum of the misses
  double wall_s = 0.0;

  int met() const;  // claims with miss 0 and measured
};
const char* to_string(ReadingEvaluation::Stage stage);  // "nominal", "lhs", "local"

struct ConsistentReading {
  std::vector<Factor> factors;
  std::vector<Claim> claims;
  ConsistentReadingOptions options;
  std::vector<ReadingEvaluation> evaluations;  // the nominal reading, the hypercube, the local stage
  std::size_t best_index = 0;                  // the lowest objective, the earliest on a tie
  std::string local_result;                    // NLopt's stop reason, or why the stage did not run
  double wall_s = 0.0;

  const ReadingEvaluation& best() const { return evaluations.at(best_index); }
  const ReadingEvaluation& nominal() const { return evaluations.front(); }
};

// Throws std::invalid_argument for bad options, an empty claim list or a factor with neither a
// range nor readings; whatever the evaluator throws passes through (a point whose claims cannot
// run is reported by the evaluator as unmeasured values, not by throwing).
ConsistentReading search_consistent_reading(const std::vector<Factor>& factors, const std::vector<Claim>& claims,
                                            const ConsistentReadingOptions& options, const ClaimEvaluator& evaluate,
                                            const std::vector<ClaimValue>& nominal_values);

}  // namespace railvv::uncertainty
