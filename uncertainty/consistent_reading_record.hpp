// The record of a consistent reading (uncertainty/consistent_reading.hpp) as `railvv
// consistent-reading --out DIR` writes it and `railvv bench --consistent-reading DIR` reads it back
// into the report: the layout of both files lives here alone.
//
//   uncertainty::write_consistent_reading(reading, "build/consistent", {{"command_line", line}});
//   const auto record = uncertainty::read_consistent_reading("build/consistent");  // for the report
//   record.table;  record.summary;  record.case_ids;
//   uncertainty::attach_consistent_reading(bench_results, record);       // into the cases' sections
//
// DIR/consistent_reading.json: the options, the inputs and their ranges, the claims (case,
// quantity, unit, the paper's value and allowed deviation, met at the nominal reading), every
// evaluation (stage, point, each claim's value and miss, objective, wall time), the best point, the
// local stage's stop reason, the table below and its summary lines, plus the caller's fields.
// DIR/consistent_reading.csv: the table, one row per claim: its value at the nominal reading and
// at the best point against the paper's value, the miss in tolerances and met / missed.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "bench/case_result.hpp"
#include "uncertainty/consistent_reading.hpp"

namespace railvv::uncertainty {

inline constexpr const char* kConsistentReadingTable = "consistent_reading";

// One row per claim (cells preformatted).
harness::Table consistent_reading_table(const ConsistentReading& reading);
// The point found, the objective, how many claims it meets of how many (and against the nominal
// reading), evaluations and wall time: a few lines of text.
std::vector<std::string> consistent_reading_summary(const ConsistentReading& reading);

// Writes both files (atomically); `extra` fields join the JSON's top level.
void write_consistent_reading(const ConsistentReading& reading, const std::filesystem::path& dir, const nlohmann::json& extra);

struct ConsistentReadingRecord {
  std::filesystem::path file;
  harness::Table table;
  std::vector<std::string> summary;
  std::vector<std::string> case_ids;  // the cases whose claims it evaluated
};

// std::runtime_error naming the file and what is missing for a folder that holds no record.
ConsistentReadingRecord read_consistent_reading(const std::filesystem::path& dir);

// The record in the report (`railvv bench --consistent-reading DIR`): each case of `results` whose
// claims it evaluated gets the table's rows of that case (table `consistent_reading`) and the
// summary as notes. Returns one line when no case of `results` is among the record's.
std::vector<std::string> attach_consistent_reading(std::vector<harness::CaseResult>& results, const ConsistentReadingRecord& record);

}  // namespace railvv::uncertainty
