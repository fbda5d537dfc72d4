// The figures of a sweep, drawn from its finished points:
//   oat                one tornado per quantity (reports/tornado.hpp: a bar per key from the
//                      smallest to the largest value over the key's points and the nominal
//                      point, the largest on top, the nominal value a line), and one line plot
//                      per key (every quantity's change from its nominal value, in %, against
//                      the key)
//   grid, lhs, sobol   one scatter plot per quantity and key
// A string-valued key is drawn at the position of its value in the --vary list.
#pragma once

#include <vector>

#include "bench/case.hpp"
#include "harness/sweep/sweep.hpp"
#include "uncertainty/band_study.hpp"

namespace railvv::harness::sweep {

std::vector<Figure> sweep_figures(const SweepOptions& options, const std::vector<PointResult>& results);

// The swing of each factor of an oat sweep for one quantity, largest first.
using uncertainty::Swing;
std::vector<Swing> oat_swings(const SweepOptions& options, const std::vector<PointResult>& results,
                              const std::string& quantity);

}  // namespace railvv::harness::sweep
