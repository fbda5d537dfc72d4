// What a case that can judge another code's results asks of that code, and the tables it judges
// (docs/external-results.md). A case opts in by giving its Case::external_request and by reading the
// quantities it checks from ResultTables that CaseContext::results hands it: railvv's model computes
// them in an ordinary bench, the external code supplied them under `railvv bench --results DIR`, so
// the same checks and reference rows judge both.
//
//   harness::ResultsRequest request(const harness::CaseContext& ctx) {   // Case::external_request
//     harness::ResultsRequest r;
//     r.summary = "the mid-span peak of the vertical point receptance";
//     r.scenarios.push_back({"track.toml", deck_text, "the configured track", {{rail_file, "rail.csv"}}});
//     r.files.push_back({"peaks.csv", "track.toml", "one row", {{"mid_span_peak", "Hz", "Hz", "..."}}});
//     return r;
//   }
//   harness::Outcome run(const harness::CaseContext& ctx) {
//     const harness::ResultTables t = ctx.results([&] { return model_tables(ctx); });
//     out.measure("mid_span_peak_Hz", t.at("peaks.csv").value("mid_span_peak_Hz"), f_closed_form);
//   }
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace railvv::harness {

// How far the results of two correct codes of this model may differ on one column: the tolerance
// of the code-to-code comparison with railvv's own results on the same scenario (bench/code_to_code.hpp,
// docs/external-results.md#code-to-code-comparison). The allowed deviation is max(abs, rel x scale),
// the scale being railvv's value (a one-row file) or railvv's largest |value| over the grid's range
// (a grid: a receptance's real part crosses zero). `why` argues it: grid, mode cut-off, the accuracy
// of a located peak.
struct CodeToCodeTolerance {
  double rel = 0.0;
  double abs = 0.0;  // in the column's unit
  std::string why;
};

// One column of a results file. Its header is `<quantity>_<unit>` (docs/conventions.md#units-and-names):
// a header with the same quantity and another unit is rejected as such. Every column but a grid's
// first declares its code-to-code tolerance.
struct ResultsColumn {
  std::string quantity;  // the name without its unit: "f", "mid_span_vertical_real"
  std::string unit;      // the header's unit suffix: "Hz", "m_per_N", "1"
  std::string unit_text;  // the unit as a person reads it: "Hz", "m/N", "-"
  std::string meaning;   // what the value is: position, direction, sign convention
  CodeToCodeTolerance code_to_code = {};

  std::string header() const { return quantity + "_" + unit; }
};

// The grid of a file's first column: strictly increasing, from `from` or below to `to` or above,
// no step coarser than the requested grid's (`points` points, both ends included). The checks read
// the rows within [from, to].
struct ResultsGrid {
  enum class Spacing { linear, logarithmic };
  Spacing spacing = Spacing::logarithmic;
  double from = 0.0;
  double to = 0.0;
  int points = 0;

  // The requested grid (what railvv's own results use).
  std::vector<double> values() const;
  // The coarsest step accepted: a ratio of neighbours (logarithmic) or a difference (linear).
  double max_step() const;
  // The rounding allowed at the ends, 1e-9 of the larger end (a grid written in decimal).
  double end_slack() const;
  // Whether x lies in [from, to], ends included to end_slack().
  bool covers(double x) const;
};

// One file an external code writes: one row (no grid) or a row per grid point.
struct ResultsFile {
  std::string name;      // "receptance.csv", in DIR/<case id>/
  std::string scenario;  // the exported deck it is computed on ("track.toml")
  std::string what;      // what its rows are
  std::vector<ResultsColumn> columns;  // with a grid, the first column is the grid's
  std::optional<ResultsGrid> grid = std::nullopt;  // none: exactly one row
  std::string grid_of = {};            // another file of the request whose grid this one repeats row by row
};

// A deck of the exported scenario, every key written out, and the data files it names: copied from
// the repository, or written from text where the case makes them in code (a cylinder's section).
struct ExportedScenario {
  std::string deck;  // file name in DIR/<case id>/
  std::string text;  // TOML
  std::string what;  // how it differs from the case's configured deck
  std::vector<std::pair<std::filesystem::path, std::string>> data_files;  // copied from, as name
  std::vector<std::pair<std::string, std::string>> written_files = {};   // name, text

  std::vector<std::string> file_names() const;  // of the data files, copied and written
};

struct ResultsRequest {
  std::string summary;  // what the case judges with the results
  std::vector<ExportedScenario> scenarios;
  std::vector<ResultsFile> files;

  const ResultsFile& file(const std::string& name) const;  // std::logic_error when it has none
};

// The numbers of one results file, column by header, in the order of the file's request.
class ResultsTable {
 public:
  void add_column(std::string header, std::vector<double> values);  // equal lengths (logic_error)
  const std::vector<double>& column(const std::string& header) const;  // logic_error when absent
  double value(const std::string& header) const;  // of a one-row table (logic_error otherwise)
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& headers() const { return headers_; }

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<double>> columns_;
};

// A case's results, by file name.
using ResultTables = std::map<std::string, ResultsTable>;

// Where a case's results come from other than its model (CaseContext::results): the tables an
// external code supplied, already read against the case's request, and a place to keep the model's:
// for `railvv export --railvv-results`, or beside supplied ones for the code-to-code comparison
// (the model then runs on the same scenario, its tables judged by nothing). Both null: an ordinary run.
struct ResultsRoute {
  std::shared_ptr<const ResultTables> supplied;
  std::shared_ptr<ResultTables> kept;
};

}  // namespace railvv::harness
