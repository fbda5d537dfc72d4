#include "model/deck/frequency_grid.hpp"

#include <string>

namespace railvv::deck {

FrequencyGrid read_frequency_grid(DeckTable& t, const FrequencyGrid& defaults, LowestFrequency lowest) {
  FrequencyGrid g;
  g.f_min_Hz = t.number("f_min_Hz", defaults.f_min_Hz,
                        lowest == LowestFrequency::positive ? Range::positive("Hz") : Range::non_negative("Hz"));
  g.f_max_Hz = t.number("f_max_Hz", defaults.f_max_Hz, Range::positive("Hz"));
  g.points = static_cast<int>(t.integer("points", defaults.points, 2, 1000000));
  if (!(g.f_max_Hz > g.f_min_Hz))
    t.fail("f_max_Hz", "must be greater than f_min_Hz (" + std::to_string(g.f_min_Hz) + " Hz)");
  return g;
}

}  // namespace railvv::deck
