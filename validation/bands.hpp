// The band under uncertainty that a failing validation case computes beside its nominal check:
// its own simulation over the inputs of references/validation/input_ranges.csv that apply to the
// case (a one-at-a-time sweep and a Latin hypercube, on the fast integrator, on threads), then the
// `<quantity>_paper_inside_band` checks, the bands' ends, tables and figures
// (uncertainty/claim_report.hpp). The nominal check is unchanged: it runs the decks as they are.
//
//   validation::BandPlan plan{"validation/coupled/wheel-flat-tangent", {"peak_vertical_N"}, 64, {}};
//   validation::add_bands(out, ctx, plan, [](const harness::CaseContext& c) { return claims_of(run(c)); });
//
// Not in --quick, and not when the case runs as a point of `railvv sweep` (its context carries
// overrides): a band around another sweep's point is not the paper's band, and it would multiply
// the sweep's cost. The band checks are then not measured (ERROR at such a point), and a note says why.
#pragma once

#include <string>
#include <vector>

#include "bench/case.hpp"
#include "uncertainty/band_study.hpp"

namespace railvv::validation {

struct BandPlan {
  std::string case_id;               // names references/<id>.csv (the paper's values) and the input rows
  std::vector<std::string> claims;   // the checked quantities that get a band
  int lhs_points = 64;
  deck::Overrides fixed;             // beyond run.integrator = "fast" (e.g. a shorter run_s that still holds the claim)
};

void add_bands(harness::Outcome& out, const harness::CaseContext& ctx, const BandPlan& plan,
               const uncertainty::Evaluate& evaluate);

}  // namespace railvv::validation
