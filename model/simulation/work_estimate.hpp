// The size of the work a deck asks for, said before the work: the rail modes to the cut-off, the
// sleepers, the frequencies of a receptance or the steps and output rows of a run, the memory of
// the big arrays and a time from documented per-unit costs. A command prints it first, warns
// where the deck is far beyond the paper's model (a warning names the key to change) and refuses
// what the machine's memory cannot hold.
//
//   WorkEstimate e = estimate_track_receptance(track_options, curve, receptance_options);
//   std::cerr << e.summary() << "\n";                     // one line
//   for (const auto& w : e.beyond_paper) std::cerr << "warning: " << w.key << ": " << w.what << "\n";
//   refuse_beyond_memory(e, available_memory_bytes(), "deck.toml");   // InputError naming the key
//
// The rail modes are the model's own count (track::CyclicRail builds them), on the deck's ring
// where that is at most kProbeModes modes long, else on a shorter ring and scaled by the length:
// the modes below the cut-off of each branch are the wavenumbers 2 pi n / L below its cut-off, so
// their number grows as L but for one mode per branch.
//
// The per-unit costs (memory and time) come from the model's data structures and `railvv perf`;
// their values and where each comes from are in docs/performance.md#the-work-estimates-costs. They
// are orders of magnitude, not a benchmark.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/simulation/scenario.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track_options.hpp"

namespace railvv::simulation {

// The paper's model, against which "far beyond" is read: 70 sleepers on 0.6 m bays and the
// rail modes to 8 kHz (TrackOptions' defaults), a 0.2 s run at the 0.1 ms output step.
inline constexpr double kFarBeyondPaper = 10.0;  // a count more than this many times the paper's warns

struct WorkWarning {
  std::string key;   // the deck key that sets the count ("track.sleepers")
  std::string what;  // the count against the paper's, and what to do
};

struct WorkEstimate {
  long rail_modes_per_rail = 0;  // the longer (outer) rail's, to track.max_frequency_Hz
  long paper_rail_modes_per_rail = 0;  // the same rail section on the paper's ring and cut-off
  int sleepers = 0;
  long frequencies = 0;   // receptance: frequency points times load cases; 0 for a run
  long steps = 0;         // run: duration over the time step; 0 for a receptance
  long output_rows = 0;   // rows of the CSV written
  double memory_bytes = 0.0;
  double seconds = 0.0;
  // The key whose count dominates the memory, and what to do about it, for a refusal.
  std::string memory_key;
  std::string memory_remedy;
  std::vector<WorkWarning> beyond_paper;

  std::string summary() const;  // "work: 1662 rail modes per rail (paper 1662), 70 sleepers, ..."
};

// The number of modes per rail of `options` on `curve`: the outer rail's (the longer one), the
// count track::Track::build keeps. std::invalid_argument as CyclicRail (a cut-off below the first
// flexible mode). `section` is options.load_rail_section().
long rail_modes_per_rail(const track::TrackOptions& options, const track::Curve& curve, const track::RailSection& section);

WorkEstimate estimate_track_receptance(const track::TrackOptions& options, const track::Curve& curve,
                                       const track::ReceptanceOptions& receptance);
// The run of `scenario` at its run.time_step_s, else at the default step of its integrator on the
// paper's model (about 4.6 us reference, 13.9 us fast: simulation.hpp); the model's own step is
// known once it is built (run_time_step_s).
WorkEstimate estimate_run(const Scenario& scenario);

// MemAvailable of /proc/meminfo, in bytes; empty where the machine does not say.
std::optional<double> available_memory_bytes();

// Throws an InputError naming `deck_file`, the key that dominates the memory and what to do, when
// the estimate exceeds `available_bytes`.
void refuse_beyond_memory(const WorkEstimate& estimate, std::optional<double> available_bytes, const std::string& deck_file);

}  // namespace railvv::simulation
