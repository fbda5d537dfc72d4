// What a line plot of a long series shows at a figure's resolution, in a few points: the
// plotting layer (plot.hpp) draws a series of many more points than the figure has pixel columns
// through it, because sending and drawing every sample of a long run's signals cost far more than
// the run (docs/performance.md#signals-and-figures-of-long-runs has the figures).
//
//   const Polyline drawn = line_envelope(x, y, /*columns=*/900, /*log_x=*/false);
//
// The series' x span (of log10 x on a log axis) is cut into 2 * columns equal bins, and the
// consecutive points of a bin keep their first, lowest, highest and last, in their order. A bin
// is at most half a pixel column of an axis autoscaled over the series, so the line through the
// kept points covers the pixels the full line covers: every peak and trough is kept, no value is
// averaged. A series of at most 8 * columns points, or whose x decreases anywhere (not a signal
// in time or frequency), is returned whole. The data files (signals.csv) keep every sample; only
// the drawing is thinned.
#pragma once

#include <vector>

namespace railvv::reports {

struct Polyline {
  std::vector<double> x, y;
};

// x and y of equal length, finite, x > 0 on a log axis (plot.hpp's drawable points); columns > 0
// (std::invalid_argument otherwise).
Polyline line_envelope(const std::vector<double>& x, const std::vector<double>& y, int columns, bool log_x);

}  // namespace railvv::reports
