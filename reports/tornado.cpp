#include "reports/tornado.hpp"

#include <algorithm>

namespace railvv::reports {

namespace {

constexpr double kHalfBar = 0.35;  // of the unit spacing between bars
constexpr const char* kBarsLabel = "each input alone over its readings";

}  // namespace

harness::Figure tornado_figure(const TornadoText& text, std::vector<TornadoBar> bars,
                               const std::vector<TornadoLine>& lines) {
  std::stable_sort(bars.begin(), bars.end(),
                   [](const TornadoBar& a, const TornadoBar& b) { return a.swing() > b.swing(); });
  harness::Figure f;
  f.name = text.name;
  f.title = text.title;
  f.x_label = text.value_axis;
  const double top = static_cast<double>(bars.size());
  for (std::size_t rank = 0; rank < bars.size(); ++rank) {
    const TornadoBar& b = bars[rank];
    const double y = top - static_cast<double>(rank);
    // A band over x = (low, high) with constant ends is a rectangle: the horizontal bar.
    f.bands.push_back({kBarsLabel, {b.low, b.high}, {y - kHalfBar, y - kHalfBar}, {y + kHalfBar, y + kHalfBar}});
    f.y_ticks.emplace_back(y, b.input);
  }
  for (const TornadoLine& l : lines) {
    f.series.push_back({l.label, {l.value, l.value}, {0.5, top + 0.5}, harness::Series::Style::lines});
  }
  return f;
}

}  // namespace railvv::reports
