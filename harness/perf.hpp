// `railvv perf`: performance benchmarks that report figures (not pass/fail checks).
//
// Each model part adds its benchmarks in harness/perf/<part>_perf.cpp through one
// `add_<part>_perf(PerfRegistry&)`, called from harness/perf/all_perf.cpp:
//
//   registry.add({"track/build", "Track model built from Table 1", [](const PerfContext& ctx) {
//     PerfResult r;
//     const auto t = time_best_of(3, [&] { build_track(options); });   // wall seconds
//     r.figures.push_back({"build time", t, "s", "<= 1 s", t <= 1.0});
//     return r;
//   }});
//
// Figures are measured on one thread; the target text and whether it was met are printed beside
// each figure. `railvv perf --only GLOB` selects benchmarks by name.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace railvv::harness {

struct PerfFigure {
  std::string name;   // e.g. "real-time factor"
  double value = 0.0;
  std::string unit;   // e.g. "s", "us", "x"
  std::string target;  // e.g. "<= 1 s"; empty when the project sets none
  std::optional<bool> meets_target;
};

struct PerfResult {
  std::vector<PerfFigure> figures;
  std::vector<std::string> notes;  // e.g. the problem size
};

struct PerfContext {
  std::filesystem::path source_dir;
  std::filesystem::path cache_dir;
};

struct PerfBenchmark {
  std::string name;   // "<part>/<what>"
  std::string title;
  std::function<PerfResult(const PerfContext&)> run;
};

class PerfRegistry {
 public:
  void add(PerfBenchmark b) { benchmarks_.push_back(std::move(b)); }
  const std::vector<PerfBenchmark>& benchmarks() const { return benchmarks_; }

 private:
  std::vector<PerfBenchmark> benchmarks_;
};

// Every benchmark (harness/perf/all_perf.cpp).
PerfRegistry all_perf();

// Best wall time in seconds of `repeats` calls of f (best-of filters scheduler noise).
double time_best_of(int repeats, const std::function<void()>& f);

}  // namespace railvv::harness
