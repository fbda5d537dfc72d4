// A folder of another code's results (`railvv bench --results DIR`, docs/external-results.md): its
// manifest, the system under test, and the strict readers of the results files that the cases'
// requests (bench/results_request.hpp) lay out in DIR/<case id>/.
//
//   const SystemUnderTest sut = read_manifest(dir);                       // DIR/manifest.toml
//   const ResultTables t = read_results(dir / c.id, c.external_request(ctx));
//   write_results(dir / c.id, request, model_tables);                     // railvv's own, same layout
//
// Reading is reading outside data: a missing file or column, a header whose unit is not the one
// asked for, a cell that is not a finite number (NaN, Inf), a grid that does not increase, stops
// short of the requested range or steps coarser than the requested grid, a one-row file with
// another number of rows: each an InputError naming the file, the line (and data row), the column
// and what the case needs. Nothing is read half.
#pragma once

#include <filesystem>
#include <string>

#include "bench/results_request.hpp"

namespace railvv::harness {

// Who ran which code: DIR/manifest.toml, shown in the report as the system under test.
struct SystemUnderTest {
  std::string code;     // the code's name
  std::string version;  // its version
  std::string run_by;   // who ran it
  std::string notes;    // free text; may be empty
  std::filesystem::path folder;  // the results folder

  std::string summary() const;  // "CODE VERSION, run by RUN_BY (FOLDER)"
};

// DIR/manifest.toml: `code`, `version`, `run_by` (required strings), `notes` (optional); any
// other key, a missing file or a wrong type is an InputError naming the file and key.
SystemUnderTest read_manifest(const std::filesystem::path& dir);
void write_manifest(const std::filesystem::path& dir, const SystemUnderTest& sut);

// One results file as `spec` asks (see the top of this header).
ResultsTable read_results_file(const std::filesystem::path& file, const ResultsFile& spec);
// Every file of `request`, from `folder`.
ResultTables read_results(const std::filesystem::path& folder, const ResultsRequest& request);
// `tables` in the request's layout (every value to 17 significant digits, so that reading them
// back gives the same doubles); a table without a requested column is a std::logic_error.
void write_results(const std::filesystem::path& folder, const ResultsRequest& request, const ResultTables& tables);

}  // namespace railvv::harness
