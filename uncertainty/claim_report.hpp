// What a validation case adds to its outcome for the claims it sweeps (uncertainty/band_study.hpp):
// per claim, the check `<quantity>_paper_inside_band` (1 when the paper's value, the reference of
// the claim's own check row, lies within the model's band), the band's ends, the model at the
// nominal reading on the study's integrator and the dominant input's swing as reported values,
// one table row (reports/claim_bands.hpp, read back by the report and the terminal summary), a
// note, and two figures: the tornado (each input's one-at-a-time range, the paper's value drawn)
// and the claim against its dominant input (its OAT points and every hypercube point, the paper's
// value drawn).
//
//   const auto table = references::read_check_table(ctx.reference("validation/coupled/wheel-flat-tangent.csv"));
//   uncertainty::add_claim_bands(out, study, table, {"peak_vertical_N"});
#pragma once

#include <string>
#include <vector>

#include "bench/case.hpp"
#include "references/check_table.hpp"
#include "uncertainty/band_study.hpp"

namespace railvv::uncertainty {

void add_claim_bands(harness::Outcome& out, const Study& study, const references::CheckTable& table,
                     const std::vector<std::string>& claims);

}  // namespace railvv::uncertainty
