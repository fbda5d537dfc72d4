#include "reports/claim_bands.hpp"

#include <algorithm>
#include <stdexcept>

#include "model/parsing/parse_number.hpp"
#include "bench/number_format.hpp"

namespace railvv::reports {

namespace {

const std::vector<std::string> kColumns = {"quantity", "unit",           "paper",          "band_min",
                                           "band_max", "paper_inside",   "explained_by",   "dominant_input",
                                           "dominant_swing", "points",   "points_total"};

double number(const std::string& cell, const std::string& column) {
  if (auto v = parsing::parse_finite(cell)) return *v;
  throw std::logic_error(std::string(kClaimBandsTable) + ": column " + column + " is not a number: '" + cell + "'");
}

}  // namespace

std::string ClaimBand::band_text() const {
  const int p = std::max(harness::precision_to_tell(band_min, band_max), 4);
  return harness::format_number(band_min, p) + " - " + harness::format_number(band_max, p) + (unit == "-" || unit.empty() ? "" : " " + unit);
}

harness::Table claim_bands_table(const std::vector<ClaimBand>& bands) {
  harness::Table t;
  t.name = kClaimBandsTable;
  t.title = "Bands under uncertainty: each claim's range over the readings of references/validation/input_ranges.csv "
            "(one-at-a-time sweep and Latin hypercube, fast integrator); not tolerances";
  t.columns = kColumns;
  for (const ClaimBand& b : bands) {
    t.rows.push_back({b.quantity, b.unit, harness::format_number(b.paper, 17), harness::format_number(b.band_min, 17), harness::format_number(b.band_max, 17), b.paper_inside ? "yes" : "no",
                      b.explained_by, b.dominant_input, harness::format_number(b.dominant_swing, 17), std::to_string(b.points),
                      std::to_string(b.points_total)});
  }
  return t;
}

std::optional<ClaimBand> find_claim_band(const harness::CaseResult& result, const std::string& quantity) {
  for (const harness::Table& t : result.tables) {
    if (t.name != kClaimBandsTable || t.columns != kColumns) continue;
    for (const auto& row : t.rows) {
      if (row.size() != kColumns.size() || row[0] != quantity) continue;
      ClaimBand b;
      b.quantity = row[0];
      b.unit = row[1];
      b.paper = number(row[2], kColumns[2]);
      b.band_min = number(row[3], kColumns[3]);
      b.band_max = number(row[4], kColumns[4]);
      b.paper_inside = row[5] == "yes";
      b.explained_by = row[6];
      b.dominant_input = row[7];
      b.dominant_swing = number(row[8], kColumns[8]);
      b.points = static_cast<int>(number(row[9], kColumns[9]));
      b.points_total = static_cast<int>(number(row[10], kColumns[10]));
      return b;
    }
  }
  return std::nullopt;
}

std::string claim_verdict(const harness::CheckResult& check, const std::optional<ClaimBand>& band) {
  if (check.status == harness::Status::pass) return "met";
  if (!band) return check.status == harness::Status::fail ? "not swept" : "not judged, not swept";
  if (band->paper_inside) return "explained by " + band->explained_by + " (band " + band->band_text() + ")";
  return "not reachable within the ranges (band " + band->band_text() + ")";
}

}  // namespace railvv::reports
