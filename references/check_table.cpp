#include "references/check_table.hpp"

#include <libfccp/csv.h>

#include "model/parsing/parse_number.hpp"

#include <cmath>
#include <fstream>
#include <string_view>

namespace railvv::references {

namespace {

std::optional<double> parse_optional_number(const std::string& text, const std::string& column,
                                            const std::filesystem::path& file, int line) {
  if (text.empty()) return std::nullopt;
  const std::optional<double> v = parsing::parse_finite(text);
  if (!v) {
    throw ReferenceError(file.string() + ":" + std::to_string(line) + ": column '" + column +
                         "': expected a number, got \"" + text + "\"");
  }
  return v;
}

constexpr std::string_view kKindPrefix = "# references: ";

// The first line, "# references: analytic|paper|measured".
ReferenceKind read_kind(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind(kKindPrefix, 0) == 0) {
    const std::string_view kind = std::string_view(line).substr(kKindPrefix.size());
    for (const ReferenceKind k : {ReferenceKind::analytic, ReferenceKind::paper, ReferenceKind::measured}) {
      if (kind == to_string(k)) return k;
    }
  }
  throw ReferenceError(file.string() + ":1: expected the first line '# references: analytic', "
                       "'# references: paper' or '# references: measured' (the kind of the table's "
                       "references, see references/check_table.hpp), got \"" + line + "\"");
}

// The comment lines after the kind line.
std::vector<std::string> read_header_comments(const std::filesystem::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // the kind line
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
    out.push_back(line.substr(line.find_first_not_of("# ") == std::string::npos
                                  ? line.size()
                                  : line.find_first_not_of("# ")));
  }
  return out;
}

}  // namespace

const char* to_string(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::analytic: return "analytic";
    case ReferenceKind::paper: return "paper";
    case ReferenceKind::measured: return "measured";
  }
  return "?";
}

double CheckRow::allowed_deviation(double reference_value) const {
  return std::max(abs_tol, rel_tol * std::abs(reference_value));
}

const CheckRow* CheckTable::find(const std::string& quantity) const {
  for (const auto& r : rows) {
    if (r.quantity == quantity) return &r;
  }
  return nullptr;
}

CheckTable read_check_table(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw ReferenceError(file.string() + ": reference table not found");
  }
  CheckTable table;
  table.file = file;
  table.kind = read_kind(file);
  table.header_comments = read_header_comments(file);
  try {
    io::CSVReader<7, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>,
                  io::throw_on_overflow, io::single_and_empty_line_comment<'#'>>
        csv(file.string());
    csv.read_header(io::ignore_no_column, "quantity", "unit", "reference", "abs_tol", "rel_tol",
                    "rationale", "provenance");
    std::string quantity, unit, reference, abs_tol, rel_tol, rationale, provenance;
    while (csv.read_row(quantity, unit, reference, abs_tol, rel_tol, rationale, provenance)) {
      const int line = static_cast<int>(csv.get_file_line());
      auto fail = [&](const std::string& what) {
        throw ReferenceError(file.string() + ":" + std::to_string(line) + ": " + what);
      };
      CheckRow row;
      row.quantity = quantity;
      row.unit = unit;
      row.line = line;
      if (quantity.empty()) fail("empty quantity");
      if (table.find(quantity)) fail("quantity '" + quantity + "' listed twice");
      if (reference != "closed-form") {
        row.reference = parse_optional_number(reference, "reference", file, line);
        if (!row.reference) fail("column 'reference': expected a number or 'closed-form'");
      }
      const auto a = parse_optional_number(abs_tol, "abs_tol", file, line);
      const auto r = parse_optional_number(rel_tol, "rel_tol", file, line);
      if (!a && !r) fail("quantity '" + quantity + "': no tolerance (abs_tol or rel_tol)");
      if (a.value_or(0.0) < 0.0 || r.value_or(0.0) < 0.0) fail("negative tolerance");
      row.abs_tol = a.value_or(0.0);
      row.rel_tol = r.value_or(0.0);
      if (rationale.empty()) fail("quantity '" + quantity + "': the tolerance needs a rationale");
      if (provenance.empty()) fail("quantity '" + quantity + "': no provenance");
      row.rationale = rationale;
      row.provenance = provenance;
      table.rows.push_back(std::move(row));
    }
  } catch (const io::error::base& e) {
    throw ReferenceError(file.string() + ": " + e.what());
  }
  if (table.rows.empty()) throw ReferenceError(file.string() + ": no rows");
  return table;
}

}  // namespace railvv::references
