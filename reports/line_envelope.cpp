#include "reports/line_envelope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace railvv::reports {

namespace {

// A bin's first, lowest, highest and last points [first, last], in their order, once each.
void keep_extremes(const std::vector<double>& x, const std::vector<double>& y, std::size_t first, std::size_t last, Polyline& out) {
  const auto [low, high] = std::minmax_element(y.begin() + first, y.begin() + last + 1);
  std::array<std::size_t, 4> kept = {first, static_cast<std::size_t>(low - y.begin()), static_cast<std::size_t>(high - y.begin()), last};
  std::sort(kept.begin(), kept.end());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    if (k > 0 && kept[k] == kept[k - 1]) continue;
    out.x.push_back(x[kept[k]]);
    out.y.push_back(y[kept[k]]);
  }
}

}  // namespace

Polyline line_envelope(const std::vector<double>& x, const std::vector<double>& y, int columns, bool log_x) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("line_envelope: " + std::to_string(x.size()) + " x values for " + std::to_string(y.size()) +
                                " y values");
  }
  if (columns <= 0) throw std::invalid_argument("line_envelope: " + std::to_string(columns) + " pixel columns");
  const std::size_t bins = 2 * static_cast<std::size_t>(columns);
  if (x.size() <= 4 * bins || !std::is_sorted(x.begin(), x.end())) return {x, y};
  auto axis = [&](double v) {
    if (!std::isfinite(v) || (log_x && v <= 0)) throw std::invalid_argument("line_envelope: x = " + std::to_string(v) + " is not drawable");
    return log_x ? std::log10(v) : v;
  };
  const double u0 = axis(x.front()), span = axis(x.back()) - u0;
  if (!(span > 0)) return {x, y};
  auto bin_of = [&](double v) { return std::min(bins - 1, static_cast<std::size_t>((axis(v) - u0) / span * double(bins))); };
  Polyline out;
  std::size_t first = 0, bin = bin_of(x[0]);
  for (std::size_t i = 1; i <= x.size(); ++i) {
    const std::size_t b = i < x.size() ? bin_of(x[i]) : bins;
    if (b == bin) continue;
    keep_extremes(x, y, first, i - 1, out);
    first = i;
    bin = b;
  }
  return out;
}

}  // namespace railvv::reports
