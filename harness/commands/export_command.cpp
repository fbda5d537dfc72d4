// `railvv export CASE_GLOB --out DIR [--railvv-results]`: for each matching case that can judge
// another code's results, its scenario and its request in DIR/<case id>/ (docs/external-results.md):
// the decks with every key written out, the data files they name, request.json and REQUEST.md.
// With --railvv-results, railvv's own results in the requested layout beside them and a
// DIR/manifest.toml naming railvv: a folder `railvv bench --results DIR` judges as it would any
// code's (the round trip, and the example of what a code writes).
#include <CLI/CLI.hpp>

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/external_results.hpp"
#include "harness/all_cases.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "harness/runner.hpp"
#include "harness/version.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/computation_error.hpp"
#include "model/io/input_error.hpp"

namespace railvv::harness {
namespace {

const char* spacing_name(ResultsGrid::Spacing s) {
  return s == ResultsGrid::Spacing::logarithmic ? "logarithmic" : "linear";
}

nlohmann::json request_json(const Case& c, const ResultsRequest& r) {
  nlohmann::json j;
  j["schema"] = "railvv-results-request/1";
  j["case"] = c.id;
  j["title"] = c.title;
  j["summary"] = r.summary;
  j["conventions"] = "docs/conventions.md";
  j["manifest"] = "manifest.toml at the top of the results folder: code, version, run_by, notes";
  j["scenarios"] = nlohmann::json::array();
  for (const ExportedScenario& s : r.scenarios) {
    j["scenarios"].push_back({{"deck", s.deck}, {"what", s.what}, {"data_files", s.file_names()}});
  }
  j["files"] = nlohmann::json::array();
  for (const ResultsFile& f : r.files) {
    nlohmann::json file{{"name", f.name}, {"scenario", f.scenario}, {"what", f.what}};
    file["columns"] = nlohmann::json::array();
    for (const ResultsColumn& col : f.columns) {
      file["columns"].push_back({{"header", col.header()}, {"unit", col.unit_text}, {"meaning", col.meaning}});
    }
    if (f.grid) {
      file["rows"] = "grid";
      file["grid"] = {{"column", f.columns.front().header()}, {"spacing", spacing_name(f.grid->spacing)},
                      {"from", f.grid->from}, {"to", f.grid->to}, {"points", f.grid->points},
                      {"max_step", f.grid->max_step()}};
      if (!f.grid_of.empty()) file["grid"]["same_as"] = f.grid_of;
    } else {
      file["rows"] = "one";
    }
    j["files"].push_back(file);
  }
  return j;
}

std::string request_markdown(const Case& c, const ResultsRequest& r) {
  std::ostringstream m;
  m << "# " << c.id << ": what railvv needs from your code\n\n" << c.title << ".\n\n" << r.summary << "\n\n"
    << "Frames, signs and units: railvv's docs/conventions.md. Write the files below into this folder, a "
       "`manifest.toml` (code, version, run_by, notes) at the top of the results folder, and run "
       "`railvv bench --results DIR --only '" << c.id << "'` (docs/external-results.md).\n\n## Scenarios\n\n";
  for (const ExportedScenario& s : r.scenarios) {
    m << "- `" << s.deck << "`: " << s.what;
    for (const std::string& name : s.file_names()) m << "; reads `" << name << "`";
    m << "\n";
  }
  m << "\n## Files to write\n";
  for (const ResultsFile& f : r.files) {
    m << "\n### `" << f.name << "` (on `" << f.scenario << "`)\n\n";
    if (f.grid) {
      m << "A row per grid point: `" << f.columns.front().header() << "` strictly increasing, from "
        << f.grid->from << " or below to " << f.grid->to << " or above, " << spacing_name(f.grid->spacing)
        << " steps no coarser than " << f.grid->points << " points over that range (" << std::setprecision(8)
        << (f.grid->spacing == ResultsGrid::Spacing::logarithmic ? "ratio of neighbours <= " : "step <= ")
        << f.grid->max_step() << ")" << (f.grid_of.empty() ? "" : "; the same grid as `" + f.grid_of + "`, row by row")
        << ".\n\n";
    } else {
      m << "One data row.\n\n";
    }
    m << "| column | unit | meaning |\n|---|---|---|\n";
    for (const ResultsColumn& col : f.columns) {
      std::string meaning;  // a bar inside a cell (|receptance|) would end it
      for (char ch : col.meaning) meaning += ch == '|' ? std::string("\\|") : std::string(1, ch);
      m << "| `" << col.header() << "` | " << col.unit_text << " | " << meaning << " |\n";
    }
  }
  return m.str();
}

void export_case(const Case& c, const ResultsRequest& request, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  for (const ExportedScenario& s : request.scenarios) {
    io::write_file_atomically(folder / s.deck, s.text);
    for (const auto& [from, name] : s.data_files) {
      std::filesystem::copy_file(from, folder / name, std::filesystem::copy_options::overwrite_existing);
    }
    for (const auto& [name, text] : s.written_files) io::write_file_atomically(folder / name, text);
  }
  io::write_file_atomically(folder / "request.json", request_json(c, request).dump(2) + "\n");
  io::write_file_atomically(folder / "REQUEST.md", request_markdown(c, request));
}

// Runs the case on railvv's model and writes its tables in the request's layout; reads them back
// with the readers a code's results go through, so that railvv's own results meet its request.
void write_railvv_results(const Case& c, const BenchOptions& options, const ResultsRequest& request,
                          const std::filesystem::path& folder) {
  ResultsRoute route;
  route.kept = std::make_shared<ResultTables>();
  const CaseResult result = run_case(c, options, [](double) {}, std::make_shared<RunMemo>(), route);
  if (route.kept->empty()) throw ComputationError(c.id + ": railvv's own run gave no results: " + result.error);
  write_results(folder, request, *route.kept);
  try {
    read_results(folder, request);
  } catch (const InputError& e) {
    throw std::logic_error(c.id + ": railvv's own results do not meet its request: " + std::string(e.what()));
  }
  std::cout << c.id << ": railvv's results written (" << to_string(result.status) << " on the ordinary checks)\n";
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Export the scenarios and requests of the cases that judge another code's "
                                           "results (docs/external-results.md)");
  auto glob = std::make_shared<std::string>();
  auto out = std::make_shared<std::filesystem::path>();
  auto railvv_results = std::make_shared<bool>(false);
  cmd->add_option("cases", *glob, "Glob over case ids (e.g. 'verification/track/*')")->required();
  cmd->add_option("--out", *out, "Folder: DIR/<case id>/ per case")->required();
  cmd->add_flag("--railvv-results", *railvv_results,
                "Also write railvv's own results in the requested layout and DIR/manifest.toml naming railvv");
  cmd->callback([glob, out, railvv_results] {
    const CaseRegistry registry = all_cases();
    const std::vector<const Case*> selected = registry.select(*glob, false);
    if (selected.empty()) throw UsageError("'" + *glob + "' matches no case (`railvv list` shows the ids)");
    BenchOptions options;
    std::vector<std::string> not_applicable;
    int exported = 0;
    for (const Case* c : selected) {
      if (!c->external_request) {
        not_applicable.push_back(c->id);
        continue;
      }
      const ResultsRequest request = c->external_request(context_for(*c, options, false));
      export_case(*c, request, *out / c->id);
      if (*railvv_results) write_railvv_results(*c, options, request, *out / c->id);
      std::cout << "exported " << c->id << " to " << (*out / c->id).string() << "\n";
      ++exported;
    }
    if (exported == 0) throw UsageError("'" + *glob + "' matches no case that takes external results");
    if (*railvv_results) {
      write_manifest(*out, {"railvv", kVersion, "railvv export --railvv-results",
                            "railvv's own model on the exported scenarios (the round trip of docs/external-results.md)",
                            *out});
    }
    for (const std::string& id : not_applicable) std::cout << "not applicable to external results: " << id << "\n";
  });
}

}  // namespace railvv::harness
