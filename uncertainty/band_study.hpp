// The band a validation case's model spans over the plausible readings of the inputs the paper
// leaves open (references/validation/input_ranges.csv): the case's own simulation, run at every
// point of a one-at-a-time sweep (each input over its readings, the others nominal: the tornado
// and the dominant input) and of a Latin hypercube over all of them at once (the band), on
// threads. The case passes a function that computes its quantities from a context; each point
// gets a copy of the case's context whose overrides are the point's readings plus `fixed`.
//
//   uncertainty::StudyOptions o;
//   o.factors = uncertainty::factors_for(inputs, "validation/coupled/wheel-flat-tangent");
//   o.fixed = {{"run.integrator", "fast", "band study"}};
//   const uncertainty::Study s = uncertainty::run_study(ctx, o, [](const harness::CaseContext& c) {
//     return uncertainty::Quantities{{"peak_vertical_N", run_flat(c).peak()}};
//   });
//   s.band("peak_vertical_N");   // min and max over every point that ran
//   s.swings("peak_vertical_N"); // each input's OAT range, largest swing first
//
// A point whose run throws is kept with its message and left out of the band; the study reports
// how many failed. Each point's result depends only on its readings, so the study is the same
// whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/case.hpp"
#include "uncertainty/design.hpp"

namespace railvv::uncertainty {

using Quantities = std::map<std::string, double>;
using Evaluate = std::function<Quantities(const harness::CaseContext&)>;

struct StudyOptions {
  std::vector<Factor> factors;
  int lhs_points = 64;     // 0: the OAT sweep alone
  std::uint64_t seed = 1;  // of the Latin hypercube
  deck::Overrides fixed;   // at every point, the nominal one included
  int threads = 0;         // 0: the machine's hardware threads
};

struct StudyPoint {
  enum class Kind { nominal, oat, lhs };
  Kind kind = Kind::nominal;
  int factor = -1;            // oat: the input it varies
  deck::Overrides overrides;  // the point's readings (not `fixed`)
  bool ok = false;
  std::string message;        // why the run failed
  Quantities quantities;
  double wall_s = 0.0;
};

// The band of one quantity: its smallest and largest value over the study's points that ran.
struct QuantityBand {
  double min = 0.0;
  double max = 0.0;
  int points = 0;  // that gave the quantity
  bool contains(double v) const { return min <= v && v <= max; }
};

// The range of one input's OAT points (with the nominal point) for one quantity.
struct Swing {
  std::size_t factor = 0;
  double low = 0.0;
  double high = 0.0;
  double swing() const { return high - low; }
};

struct Study {
  std::vector<Factor> factors;
  std::vector<StudyPoint> points;  // nominal, then OAT in factor order, then LHS
  double wall_s = 0.0;
  int threads = 1;

  int failed() const;
  std::optional<double> nominal(const std::string& quantity) const;
  std::optional<QuantityBand> band(const std::string& quantity) const;
  std::vector<Swing> swings(const std::string& quantity) const;  // largest first
};

// Each factor's range over its one-at-a-time values (factor index, value) and the nominal value,
// largest swing first; a factor with no value and no nominal is left out.
std::vector<Swing> oat_swings(std::size_t factor_count, std::optional<double> nominal,
                              const std::vector<std::pair<std::size_t, double>>& values);

Study run_study(const harness::CaseContext& ctx, const StudyOptions& options, const Evaluate& evaluate);

// The x coordinate of a reading in a figure: the number, or a string's position in the readings.
double reading_position(const Factor& factor, const deck::Override::Value& value);

}  // namespace railvv::uncertainty
