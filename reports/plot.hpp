// The plotting layer: draws a harness::Figure with gnuplot (through gnuplot-iostream) as PNG
// (pngcairo) and SVG. Every figure of every case goes through here, so all share one look.
//
//   reports::PlotOptions opts;                    // sizes, fonts; defaults suit the HTML report
//   reports::plot_figure(figure, out_dir, opts);  // writes <out_dir>/<figure.name>.png and .svg
//
// Log axes drop non-positive values from that series (gnuplot would refuse the whole plot), and
// say so in the key. Bars use the series' x as the bar centres (third-octave bands). Bands of one
// label share a colour and a key entry; a figure with y_ticks names its y positions (tornado.hpp). A line
// series of many more points than the figure has pixel columns is drawn through its envelope at
// that resolution (line_envelope.hpp: every peak kept), which is what keeps long signals' figures
// from costing more than their simulation.
#pragma once

#include <filesystem>
#include <vector>

#include "bench/case.hpp"

namespace railvv::reports {

struct PlotOptions {
  int width_px = 900;   // PNG size; the SVG uses the same aspect ratio
  int height_px = 540;
  int font_size_pt = 10;
};

// Returns the files written (PNG first). Throws std::runtime_error when gnuplot fails.
std::vector<std::filesystem::path> plot_figure(const harness::Figure& figure,
                                               const std::filesystem::path& out_dir,
                                               const PlotOptions& options = {});

}  // namespace railvv::reports
