// The band under uncertainty of a paper's claim, as a validation case records it and as the
// report's claims table and the bench's terminal summary read it back. A case that sweeps its
// inputs (uncertainty/claim_report.hpp) adds one table named kClaimBandsTable to its result, one
// row per claim (a checked quantity); everything here reads or writes that table, so the layout
// lives in one place.
//
//   out.add_table(reports::claim_bands_table(bands));           // in the case
//   if (auto b = reports::find_claim_band(result, "peak_vertical_N"))
//     reports::claim_verdict(check, *b);                       // "explained by excitation.flat_depth_m (...)"
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/case_result.hpp"

namespace railvv::reports {

inline constexpr const char* kClaimBandsTable = "claim_bands";

struct ClaimBand {
  std::string quantity;      // the claim's checked quantity
  std::string unit;
  double paper = 0.0;        // the check table's reference
  double band_min = 0.0;     // the model's range over references/validation/input_ranges.csv
  double band_max = 0.0;
  bool paper_inside = false;
  std::string explained_by;  // the input whose readings alone reach the paper's value, or how several do; empty if none
  std::string dominant_input;  // largest OAT swing
  double dominant_swing = 0.0;
  int points = 0;            // that gave the quantity
  int points_total = 0;

  std::string band_text() const;  // "152.5k - 183.6k N"
};

harness::Table claim_bands_table(const std::vector<ClaimBand>& bands);
std::optional<ClaimBand> find_claim_band(const harness::CaseResult& result, const std::string& quantity);

// "met" (the nominal check passes), "explained by INPUT (band lo - hi)", "not reachable within the
// ranges (band lo - hi)", or the check's status when no band was computed.
std::string claim_verdict(const harness::CheckResult& check, const std::optional<ClaimBand>& band);

}  // namespace railvv::reports
