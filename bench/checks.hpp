// Joins what a case measured with its check table (references/<id>.csv) into verdicts.
//
//   auto table = references::read_check_table(ctx.reference(id + ".csv"));
//   std::vector<CheckResult> checks = evaluate_checks(table, outcome);
//
// A row that was not measured, a measurement without a row, a closed-form row measured without
// its closed-form value (or a numeric row measured with one), and a non-finite measurement are
// ERRORs: a check can fail, but it cannot be skipped.
#pragma once

#include <vector>

#include "bench/case_result.hpp"
#include "references/check_table.hpp"

namespace railvv::harness {

std::vector<CheckResult> evaluate_checks(const references::CheckTable& table, const Outcome& outcome);

// PASS when every check passes; ERROR when any is ERROR; FAIL otherwise.
Status overall_status(const std::vector<CheckResult>& checks);

}  // namespace railvv::harness
