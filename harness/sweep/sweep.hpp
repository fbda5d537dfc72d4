// A sweep: one case of the bench run over deck overrides, point by point, with every quantity the
// case measures or reports recorded per point. `railvv sweep` is its command line.
//
//   sweep::SweepOptions o;
//   o.case_id = "validation/coupled/wheel-flat-tangent";
//   o.factors = {sweep::Factor::parse("run.speed_kmh=100,150,200")};
//   o.design = sweep::Design::parse("oat");
//   o.out_dir = "build/sweeps/flat";
//   sweep::SweepSummary s = sweep::run_sweep(all_cases(), o);   // throws SweepError / DeckError
//
// The points run the case's own run function (harness::run_case) with the point's overrides and
// `run.integrator` set over every deck the case reads. Before any point runs, each override is
// read, at each end of its range and each value of its list, by the scenario reader of every deck
// the case lists in Case::decks, so an unknown key or a bad value is the deck's own error.
//
// Output folder (docs/sweeps-and-bands.md#sweeps):
//   sweep.json    the command, the nominal decks' text, the design, the model's version
//   points.jsonl  the journal: one JSON line per finished point, appended and flushed as each
//                 point finishes (a killed sweep loses only the points in flight)
//   points.csv    the journal as a table sorted by point index, rewritten whole (atomically)
//                 after every point: index, status, the varied keys, every quantity with its
//                 unit, the case's verdict at the point, wall time, message
//   figures/      tornado and line plots (oat) or scatter plots (grid, lhs, sobol), PNG and SVG
// Running the same command on an existing folder resumes it: the journal's points are skipped. A
// different command on it is refused. A point whose run throws is recorded as failed, with its
// message, and the others go on.
//
// Parallel: `jobs` threads take points in turn; under `mpirun` (sweep::MpiWorld) rank 0 hands
// out points to every rank as they ask (points differ in cost) and alone writes the folder. Each
// point's result depends only on the point, so all three ways give the same points.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/case_registry.hpp"
#include "bench/case_result.hpp"
#include "model/simulation/run_options.hpp"
#include "uncertainty/design.hpp"

namespace railvv::harness::sweep {

// The factors and designs live below the harness, where the cases' own bands use them too.
using uncertainty::Design;
using uncertainty::DesignPoint;
using uncertainty::Factor;
using uncertainty::make_points;
using uncertainty::SweepError;
using uncertainty::unit_of_key;

class MpiWorld;

struct SweepOptions {
  std::string case_id;
  std::vector<Factor> factors;
  Design design;
  simulation::Integrator integrator = simulation::Integrator::fast;  // set as run.integrator in every deck
  std::filesystem::path out_dir;     // required
  int jobs = 1;                      // threads on this process (under MPI: per rank)
  std::filesystem::path source_dir;  // repository root; empty: deck::source_dir()
  std::filesystem::path cache_dir;   // empty: <source_dir>/build/cache
  bool figures = true;
  std::string command_line;          // as typed, for sweep.json

  std::string summary() const;  // one line per option, as the command prints it at the start
};

// One quantity of a point: measured (with a check row) or reported by the case.
struct Quantity {
  std::string name;
  std::string unit;
  double value = 0.0;
};

struct PointResult {
  int index = 0;
  std::vector<std::string> values;  // of the varied keys, in factor order ("nominal": not set)
  bool ok = false;                  // the case ran (its checks may still fail)
  std::string verdict;              // the case's status at the point: PASS, FAIL, ERROR
  double wall_s = 0.0;
  std::string message;              // why it failed, empty otherwise
  std::vector<Quantity> quantities;
};

struct SweepSummary {
  int points = 0;
  int skipped = 0;  // finished before (resumed)
  int failed = 0;
  double wall_s = 0.0;
  std::vector<PointResult> results;                // every point, by index
  std::vector<std::filesystem::path> figure_files;  // written under out_dir/figures
};

// Runs the sweep; `world` is null outside MPI. Throws SweepError or deck::DeckError for bad input,
// before any point runs.
SweepSummary run_sweep(const CaseRegistry& registry, const SweepOptions& options, MpiWorld* world = nullptr);

// The quantities of a case's result, in its order: checked ones first, then the reported ones.
std::vector<Quantity> quantities_of(const CaseResult& result);

}  // namespace railvv::harness::sweep
