// The inputs the paper leaves open and their plausible readings, read from
// references/validation/input_ranges.csv: the factors over which a validation case computes the
// band its model spans (uncertainty/band_study.hpp).
//
//   const auto inputs = uncertainty::read_input_ranges(ctx.reference("validation/input_ranges.csv"));
//   std::vector<uncertainty::Factor> f = uncertainty::factors_for(inputs, "validation/coupled/wheel-flat-tangent");
//
// Format (fast-cpp-csv-parser, '#' lines are the file's provenance; the header comment of the file
// documents each column): key,nominal,low,high,readings,oat_levels,unit,applies_to,why,source. A row
// is a range (low < high, numbers, with oat_levels >= 2) or a list of readings separated by ';'
// (deck::Override::parse_value: numbers, true/false, strings), never both. Every malformed row is
// an InputRangeError naming the file, the line and the column. Adding an input is adding a row.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/input_error.hpp"
#include "uncertainty/design.hpp"

namespace railvv::uncertainty {

class InputRangeError : public InputError {
 public:
  using InputError::InputError;
};

struct InputRange {
  Factor factor;                         // the key with its range (and OAT levels) or readings
  std::string nominal;                   // what the decks read, as documented
  std::string unit;
  std::vector<std::string> applies_to;   // case-id globs
  std::string why;
  std::string source;
  int line = 0;

  bool applies(const std::string& case_id) const;
};

std::vector<InputRange> read_input_ranges(const std::filesystem::path& file);

// The factors of the rows that apply to `case_id`, in the file's order.
std::vector<Factor> factors_for(const std::vector<InputRange>& inputs, const std::string& case_id);

}  // namespace railvv::uncertainty
