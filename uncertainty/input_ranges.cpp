#include "uncertainty/input_ranges.hpp"

#include <fnmatch.h>
#include <libfccp/csv.h>

#include <sstream>

#include "model/parsing/parse_number.hpp"

namespace railvv::uncertainty {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ';')) {
    const auto b = part.find_first_not_of(" \t"), e = part.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? std::string() : part.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

bool InputRange::applies(const std::string& case_id) const {
  for (const std::string& glob : applies_to) {
    if (fnmatch(glob.c_str(), case_id.c_str(), 0) == 0) return true;
  }
  return false;
}

std::vector<InputRange> read_input_ranges(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputRangeError(file.string() + ": input ranges not found");
  std::vector<InputRange> rows;
  try {
    io::CSVReader<10, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        csv(file.string());
    csv.read_header(io::ignore_no_column, "key", "nominal", "low", "high", "readings", "oat_levels", "unit", "applies_to",
                    "why", "source");
    std::string key, nominal, low, high, readings, oat_levels, unit, applies_to, why, source;
    while (csv.read_row(key, nominal, low, high, readings, oat_levels, unit, applies_to, why, source)) {
      const int line = static_cast<int>(csv.get_file_line());
      const auto fail = [&](const std::string& column, const std::string& what) {
        throw InputRangeError(file.string() + ":" + std::to_string(line) + ": column '" + column + "': " + what);
      };
      InputRange r;
      r.line = line;
      if (key.empty() || key.find('.') == std::string::npos) fail("key", "expected a dotted deck key (table.key), got \"" + key + "\"");
      for (const InputRange& other : rows) {
        if (other.factor.key == key) fail("key", "'" + key + "' is listed twice (also line " + std::to_string(other.line) + ")");
      }
      r.factor.key = key;
      const bool is_range = !low.empty() || !high.empty();
      if (is_range == !readings.empty()) fail("readings", "give either low and high (a range) or readings (v1;v2;...), not both nor neither");
      if (is_range) {
        const auto lo = parsing::parse_finite(low), hi = parsing::parse_finite(high);
        if (!lo) fail("low", "expected a number, got \"" + low + "\"");
        if (!hi) fail("high", "expected a number, got \"" + high + "\"");
        if (!(*lo < *hi)) fail("high", "a range needs low < high");
        const auto n = parsing::parse_finite(oat_levels);
        if (!n || *n < 2 || *n != static_cast<int>(*n)) fail("oat_levels", "a range needs a whole number of OAT levels >= 2, got \"" + oat_levels + "\"");
        r.factor.range = FactorRange{*lo, *hi, static_cast<int>(*n)};
      } else {
        if (!oat_levels.empty()) fail("oat_levels", "readings take no OAT levels (each reading is one)");
        for (const std::string& v : split_list(readings)) {
          if (v.empty()) fail("readings", "an empty reading in \"" + readings + "\"");
          r.factor.values.push_back(deck::Override::parse_value(v));
        }
      }
      if (unit != unit_of_key(key)) fail("unit", "'" + key + "' is in " + unit_of_key(key) + " (from its suffix), the row says \"" + unit + "\"");
      r.unit = unit;
      r.applies_to = split_list(applies_to);
      if (applies_to.empty()) fail("applies_to", "no case (expected case-id globs separated by ';')");
      if (why.empty()) fail("why", "the readings need an argument");
      if (source.empty()) fail("source", "no source");
      r.nominal = nominal;
      r.why = why;
      r.source = source;
      rows.push_back(std::move(r));
    }
  } catch (const io::error::base& e) {
    throw InputRangeError(file.string() + ": " + e.what());
  }
  if (rows.empty()) throw InputRangeError(file.string() + ": no rows");
  return rows;
}

std::vector<Factor> factors_for(const std::vector<InputRange>& inputs, const std::string& case_id) {
  std::vector<Factor> out;
  for (const InputRange& r : inputs) {
    if (r.applies(case_id)) out.push_back(r.factor);
  }
  return out;
}

}  // namespace railvv::uncertainty
