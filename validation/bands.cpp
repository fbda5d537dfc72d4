#include "validation/bands.hpp"

#include "references/check_table.hpp"
#include "uncertainty/claim_report.hpp"
#include "uncertainty/input_ranges.hpp"

namespace railvv::validation {

void add_bands(harness::Outcome& out, const harness::CaseContext& ctx, const BandPlan& plan,
               const uncertainty::Evaluate& evaluate) {
  if (ctx.quick || !ctx.overrides.empty()) {
    out.note("No band under uncertainty: " + std::string(ctx.quick ? "--quick" : "the case runs as a point of a sweep") +
             " (docs/sweeps-and-bands.md#bands-under-uncertainty).");
    return;
  }
  uncertainty::StudyOptions o;
  o.factors = uncertainty::factors_for(uncertainty::read_input_ranges(ctx.reference("validation/input_ranges.csv")), plan.case_id);
  o.lhs_points = plan.lhs_points;
  o.fixed = {{"run.integrator", std::string("fast"), "band study"}};
  o.fixed.insert(o.fixed.end(), plan.fixed.begin(), plan.fixed.end());
  const uncertainty::Study study = uncertainty::run_study(ctx, o, evaluate);
  uncertainty::add_claim_bands(out, study, references::read_check_table(ctx.reference(plan.case_id + ".csv")), plan.claims);
}

}  // namespace railvv::validation
