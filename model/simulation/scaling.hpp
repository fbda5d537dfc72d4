// How the fast path's cost grows with the model's size (`railvv perf`'s scaling figures): the
// real-time factor of FastIntegrator against the number of wheelset modes (wheelset
// max_frequency_Hz, rigid included), the rails' cut-off frequency (track max_frequency_Hz, hence
// rail modes) and the number of sleepers, each swept from a base scenario with the others kept.
//
//   std::vector<ScalingPoint> pts = fast_path_scaling(scenario, cache_dir, 0.01);
//   for (const auto& p : pts) std::cout << p.summary() << "\n";
//
// Each point builds its model (the wheelset's modes are cached on disk), starts from its steady
// state and runs `duration_s` at fast_time_step_s() three times, keeping the fastest run's
// timings (wall-clock, one thread; with the phases timed, FastIntegratorOptions::phase_timing,
// so that each time per step includes those clock reads).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "model/simulation/fast_integrator.hpp"
#include "model/simulation/scenario.hpp"

namespace railvv::simulation {

struct ScalingPoint {
  std::string parameter;  // "wheelset modes", "rail cut-off", "sleepers"
  double value = 0.0;     // the swept setting: wheelset or rail max_frequency_Hz (0: rigid), N
  int wheelset_modes = 0, rail_modes = 0, sleepers = 0;  // rail modes: both rails
  double time_step_s = 0.0;
  double us_per_step = 0.0;
  double real_time_factor = 0.0;
  StepTiming timing;
  long steps = 0;
  std::string summary() const;
};

// The sweeps: wheelset rigid, 2000, 3000, 4300 Hz; rails 2000, 4000, 8000 Hz; 20, 35, 70 sleepers.
std::vector<ScalingPoint> fast_path_scaling(const Scenario& base, const std::filesystem::path& cache_dir, double duration_s);

}  // namespace railvv::simulation
