// What `railvv receptance` and `railvv simulate` say before their long work (commands.hpp).
#include <iostream>

#include "harness/commands.hpp"
#include "model/simulation/work_estimate.hpp"

namespace railvv::harness {

void announce_work(const simulation::WorkEstimate& work, const std::string& deck_file) {
  std::cerr << "railvv: " << work.summary() << "\n";
  for (const simulation::WorkWarning& w : work.beyond_paper) {
    std::cerr << "railvv: warning: " << deck_file << ": " << w.key << ": " << w.what << " (far beyond: more than "
              << simulation::kFarBeyondPaper << " times)\n";
  }
  simulation::refuse_beyond_memory(work, simulation::available_memory_bytes(), deck_file);
}

}  // namespace railvv::harness
