// The tornado figure of a one-at-a-time study: how far each input alone moves one quantity. One
// horizontal bar per input, from the lowest to the highest value the quantity took over that
// input's readings (the others nominal), labelled on the y axis with the input and its readings,
// the largest swing on top; reference values (the nominal reading's, the paper's) as vertical
// lines. The bars share one colour and one key entry, so the key never runs out of colours.
//
//   harness::Figure f = reports::tornado_figure(
//       {"tornado-peak_N", "Tornado: peak_N over each input, the others nominal", "peak_N [N]"},
//       {{"track.pad_stiffness_N_per_m = 1e8 .. 3e8", 151e3, 168e3}, {"excitation.flat_depth_m = ...", ...}},
//       {{"model, nominal reading", 160e3}, {"paper", 175e3}});
//   out.add_figure(std::move(f));   // drawn by reports::plot_figure like any figure
#pragma once

#include <string>
#include <vector>

#include "bench/case.hpp"

namespace railvv::reports {

struct TornadoText {
  std::string name;        // the figure's file stem
  std::string title;
  std::string value_axis;  // the quantity and its unit: "peak_N [N]"
};

struct TornadoBar {
  std::string input;  // the input and its readings, as the y axis shows it
  double low = 0.0;   // the quantity's range over the input's readings
  double high = 0.0;
  double swing() const { return high - low; }
};

struct TornadoLine {
  std::string label;  // "paper"
  double value = 0.0;
};

// The bars in any order (drawn largest swing on top, equal swings in the given order).
harness::Figure tornado_figure(const TornadoText& text, std::vector<TornadoBar> bars,
                               const std::vector<TornadoLine>& lines);

}  // namespace railvv::reports
