// The code-to-code comparison (docs/external-results.md#code-to-code-comparison): under
// `railvv bench --results DIR`, another code's results against railvv's own tables on the same
// exported scenario, per requested column, with the tolerance the case declared next to the column
// (CodeToCodeTolerance, bench/results_request.hpp). It says where two codes of this model differ; it
// is no verdict: the case's status stays that of its checks against the closed forms and the paper.
//
//   ResultsRoute route{supplied, std::make_shared<ResultTables>()};   // the model runs beside them
//   ... the case runs with ctx.results_route = route ...
//   result.code_to_code = compare_codes(c.external_request(ctx), *route.supplied, *route.kept);
//
// One CheckResult per column but a grid's first, named "<file>/<header>": measured is the other
// code's value, reference railvv's. A one-row value is compared directly (allowed: max(abs, rel x
// |railvv|)); a grid column at railvv's grid points within the range, the other code's column
// interpolated linearly in the grid variable where its grid differs, at the row of the largest
// deviation (allowed: max(abs, rel x railvv's largest |value| over the range), shown as an
// absolute tolerance). A column without a declared tolerance is a std::logic_error.
#pragma once

#include <vector>

#include "bench/case_result.hpp"
#include "bench/results_request.hpp"

namespace railvv::harness {

std::vector<CheckResult> compare_codes(const ResultsRequest& request, const ResultTables& external,
                                       const ResultTables& railvv);

// "agrees", "differs", or "ERROR" (a value not finite).
const char* agreement_text(const CheckResult& comparison);

}  // namespace railvv::harness
