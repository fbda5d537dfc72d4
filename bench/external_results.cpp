#include "bench/external_results.hpp"

#include <libfccp/csv.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "model/deck/deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "model/parsing/parse_number.hpp"

namespace railvv::harness {

namespace {

using Comments = ::io::single_and_empty_line_comment<'#'>;
using Trim = ::io::trim_chars<' ', '\t'>;

// The cells of one line, trimmed (results are numbers and plain names: no quoting).
std::vector<std::string> cells(char* line) {
  std::vector<std::string> out;
  char* begin = line;
  for (;;) {
    char* end = begin;
    while (*end != ',' && *end != '\0') ++end;
    const bool last = *end == '\0';
    char* b = begin;
    char* e = end;
    Trim::trim(b, e);
    out.emplace_back(b, e);
    if (last) break;
    begin = end + 1;
  }
  return out;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

std::string column_text(const ResultsColumn& c) {
  return "'" + c.header() + "' (" + c.unit_text + ": " + c.meaning + ")";
}

std::string at(long line, long row, const std::string& header) {
  return "line " + std::to_string(line) + " (data row " + std::to_string(row) + "), column '" + header + "'";
}

// The header's index of each requested column.
std::vector<std::size_t> match_header(const std::vector<std::string>& header, const ResultsFile& spec,
                                      const std::string& file, long line) {
  std::vector<std::size_t> index;
  for (const ResultsColumn& c : spec.columns) {
    std::size_t found = header.size();
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] != c.header()) continue;
      if (found != header.size()) {
        throw InputError(file, "line " + std::to_string(line) + ", header", "column '" + c.header() + "' appears twice");
      }
      found = i;
    }
    if (found == header.size()) {
      for (const std::string& h : header) {
        const bool same_quantity = h.rfind(c.quantity + "_", 0) == 0;
        bool requested = false;
        for (const ResultsColumn& other : spec.columns) requested = requested || other.header() == h;
        if (same_quantity && !requested) {
          throw InputError(file, "line " + std::to_string(line) + ", column '" + h + "'",
                           "other units than the case needs: " + column_text(c));
        }
      }
      throw InputError(file, "line " + std::to_string(line) + ", header", "missing column " + column_text(c));
    }
    index.push_back(found);
  }
  return index;
}

double finite_cell(const std::string& text, const std::string& file, long line, long row, const ResultsColumn& c) {
  if (const auto v = parsing::parse_finite(text)) return *v;
  char* end = nullptr;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  const bool not_finite = !text.empty() && end == text.c_str() + text.size() && !std::isfinite(v);
  throw InputError(file, at(line, row, c.header()),
                   not_finite ? "\"" + text + "\" is not finite (NaN or Inf): the case needs a finite number in " + c.unit_text
                              : "expected a number in " + c.unit_text + ", got \"" + text + "\"");
}

// The grid of the first column: increasing (checked row by row), then its range and its steps.
void check_grid(const std::vector<double>& x, const std::vector<long>& lines, const ResultsGrid& g,
                const std::string& file, const ResultsColumn& c) {
  const std::string unit = " " + c.unit_text;
  const std::string needed = "the case needs " + number_text(g.from) + " to " + number_text(g.to) + unit;
  const double slack = g.end_slack();
  if (x.front() > g.from + slack) {
    throw InputError(file, at(lines.front(), 1, c.header()),
                     "the grid starts at " + number_text(x.front()) + unit + ": too short, " + needed);
  }
  if (x.back() < g.to - slack) {
    throw InputError(file, at(lines.back(), static_cast<long>(x.size()), c.header()),
                     "the grid ends at " + number_text(x.back()) + unit + ": too short, " + needed);
  }
  const bool log = g.spacing == ResultsGrid::Spacing::logarithmic;
  const double allowed = g.max_step();
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i] <= g.from || x[i - 1] >= g.to) continue;  // a step outside the range is not read
    const double step = log ? x[i] / x[i - 1] : x[i] - x[i - 1];
    if (step > allowed * (1.0 + 1e-9)) {
      throw InputError(file, at(lines[i], static_cast<long>(i + 1), c.header()),
                       "the step from " + number_text(x[i - 1]) + " to " + number_text(x[i]) + unit +
                           " is too coarse: the case needs " +
                           (log ? "a ratio of neighbours <= " + number_text(allowed) + " (" +
                                      std::to_string(g.points) + " log-spaced points from " + number_text(g.from) +
                                      " to " + number_text(g.to) + unit + ")"
                                : "steps <= " + number_text(allowed) + unit));
    }
  }
}

}  // namespace

std::string SystemUnderTest::summary() const {
  return code + " " + version + ", run by " + run_by + " (" + folder.string() + ")";
}

SystemUnderTest read_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "manifest.toml";
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string(), "",
                     "missing: a results folder names its system under test there (code, version, run_by, notes; "
                     "docs/external-results.md#manifesttoml)");
  }
  const deck::Deck d = deck::Deck::load(file);
  deck::DeckTable t = d.root();
  auto required = [&](const char* key) {
    const std::optional<std::string> v = t.optional_string(key);
    if (!v || v->empty()) t.fail(key, "required, a non-empty string");
    return *v;
  };
  SystemUnderTest s;
  s.code = required("code");
  s.version = required("version");
  s.run_by = required("run_by");
  s.notes = t.string("notes", "");
  t.finish();
  s.folder = dir;
  return s;
}

void write_manifest(const std::filesystem::path& dir, const SystemUnderTest& s) {
  auto quoted = [](const std::string& v) {
    std::string q = "\"";
    for (char ch : v) q += ch == '"' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch);
    return q + "\"";
  };
  std::filesystem::create_directories(dir);
  io::write_file_atomically(dir / "manifest.toml", "code = " + quoted(s.code) + "\nversion = " + quoted(s.version) +
                                                       "\nrun_by = " + quoted(s.run_by) + "\nnotes = " +
                                                       quoted(s.notes) + "\n");
}

ResultsTable read_results_file(const std::filesystem::path& path, const ResultsFile& spec) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(file, "", "missing: the case needs it (" + spec.what + ", computed on " + spec.scenario + ")");
  }
  std::vector<std::vector<double>> values(spec.columns.size());
  std::vector<long> lines;
  try {
    ::io::LineReader in(file);
    char* line = nullptr;
    do {
      line = in.next_line();
    } while (line != nullptr && Comments::is_comment(line));
    if (line == nullptr) throw InputError(file, "", "no header row (the case needs " + column_text(spec.columns.front()) + ", ...)");
    const long header_line = static_cast<long>(in.get_file_line());
    const std::vector<std::string> header = cells(line);
    const std::vector<std::size_t> index = match_header(header, spec, file, header_line);
    while ((line = in.next_line()) != nullptr) {
      if (Comments::is_comment(line)) continue;
      const long n = static_cast<long>(in.get_file_line()), row = static_cast<long>(lines.size()) + 1;
      const std::vector<std::string> row_cells = cells(line);
      if (row_cells.size() != header.size()) {
        throw InputError(file, "line " + std::to_string(n) + " (data row " + std::to_string(row) + ")",
                         std::to_string(row_cells.size()) + " cells; the header has " + std::to_string(header.size()));
      }
      if (!spec.grid && row > 1) {
        throw InputError(file, "line " + std::to_string(n) + " (data row " + std::to_string(row) + ")",
                         "a second data row: the case needs exactly one (" + spec.what + ")");
      }
      for (std::size_t c = 0; c < spec.columns.size(); ++c) {
        const double v = finite_cell(row_cells[index[c]], file, n, row, spec.columns[c]);
        if (spec.grid && c == 0 && !values[0].empty() && !(v > values[0].back())) {
          throw InputError(file, at(n, row, spec.columns[0].header()),
                           number_text(v) + " " + spec.columns[0].unit_text + " does not increase (previous row: " +
                               number_text(values[0].back()) + "); the case needs a strictly increasing grid");
        }
        values[c].push_back(v);
      }
      lines.push_back(n);
    }
  } catch (const ::io::error::base& e) {
    throw InputError(file + ": " + e.what());
  }
  if (lines.empty()) {
    throw InputError(file, "", "no data rows: the case needs " + std::string(spec.grid ? "a grid of rows" : "one row") +
                                   " (" + spec.what + ")");
  }
  if (spec.grid) check_grid(values[0], lines, *spec.grid, file, spec.columns[0]);
  ResultsTable table;
  for (std::size_t c = 0; c < spec.columns.size(); ++c) table.add_column(spec.columns[c].header(), std::move(values[c]));
  return table;
}

ResultTables read_results(const std::filesystem::path& folder, const ResultsRequest& request) {
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(folder.string(), "",
                     "missing: the case's results folder (`railvv export` writes its request there: request.json, REQUEST.md)");
  }
  ResultTables tables;
  for (const ResultsFile& f : request.files) tables.emplace(f.name, read_results_file(folder / f.name, f));
  for (const ResultsFile& f : request.files) {
    if (f.grid_of.empty()) continue;
    const ResultsColumn& grid = f.columns.front();
    const std::vector<double>& own = tables.at(f.name).column(grid.header());
    const std::vector<double>& other = tables.at(f.grid_of).column(request.file(f.grid_of).columns.front().header());
    for (std::size_t i = 0; i < std::max(own.size(), other.size()); ++i) {
      if (i < own.size() && i < other.size() && own[i] == other[i]) continue;
      throw InputError((folder / f.name).string(), "data row " + std::to_string(i + 1) + ", column '" + grid.header() + "'",
                       "the case needs the grid of " + f.grid_of + " row by row (" +
                           (i < other.size() ? number_text(other[i]) + " " + grid.unit_text : "no such row there") + ")");
    }
  }
  return tables;
}

void write_results(const std::filesystem::path& folder, const ResultsRequest& request, const ResultTables& tables) {
  std::filesystem::create_directories(folder);
  for (const ResultsFile& f : request.files) {
    const auto t = tables.find(f.name);
    if (t == tables.end()) throw std::logic_error("write_results: no table for '" + f.name + "'");
    std::vector<const std::vector<double>*> columns;
    for (const ResultsColumn& c : f.columns) columns.push_back(&t->second.column(c.header()));
    io::AtomicFile out(folder / f.name);
    for (std::size_t c = 0; c < f.columns.size(); ++c) out.stream() << (c ? "," : "") << f.columns[c].header();
    out.stream() << "\n" << std::setprecision(17);
    for (std::size_t r = 0; r < t->second.rows(); ++r) {
      for (std::size_t c = 0; c < columns.size(); ++c) out.stream() << (c ? "," : "") << (*columns[c])[r];
      out.stream() << "\n";
    }
    out.commit();
  }
}

}  // namespace railvv::harness
