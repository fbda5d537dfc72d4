#include <chrono>

#include "harness/perf.hpp"

namespace railvv::harness {

void add_track_perf(PerfRegistry& registry);
void add_contact_perf(PerfRegistry& registry);
void add_wheelset_perf(PerfRegistry& registry);
void add_calibration_perf(PerfRegistry& registry);
void add_simulation_perf(PerfRegistry& registry);
void add_fast_path_perf(PerfRegistry& registry);

PerfRegistry all_perf() {
  PerfRegistry registry;
  add_contact_perf(registry);
  add_track_perf(registry);
  add_wheelset_perf(registry);
  add_calibration_perf(registry);
  add_simulation_perf(registry);
  add_fast_path_perf(registry);
  return registry;
}

double time_best_of(int repeats, const std::function<void()>& f) {
  double best = 0.0;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (i == 0 || s < best) best = s;
  }
  return best;
}

}  // namespace railvv::harness
