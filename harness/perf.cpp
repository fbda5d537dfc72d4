#include "harness/perf.hpp"

#include <chrono>

namespace railvv::harness {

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
