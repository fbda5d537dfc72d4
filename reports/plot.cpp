#include "reports/plot.hpp"

#include <gnuplot-iostream.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "model/io/atomic_file.hpp"
#include "reports/line_envelope.hpp"

namespace railvv::reports {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool log_x(harness::Figure::Axes a) {
  return a == harness::Figure::Axes::log_x || a == harness::Figure::Axes::log_log;
}
bool log_y(harness::Figure::Axes a) {
  return a == harness::Figure::Axes::log_y || a == harness::Figure::Axes::log_log;
}

// The points gnuplot can draw on these axes.
std::tuple<std::vector<double>, std::vector<double>, std::vector<double>> drawable(
    const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& y2,
    harness::Figure::Axes axes) {
  std::vector<double> xs, ys, y2s;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    const double b = y2.empty() ? y[i] : y2[i];
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(b)) continue;
    if (log_x(axes) && x[i] <= 0) continue;
    if (log_y(axes) && (y[i] <= 0 || b <= 0)) continue;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
    y2s.push_back(b);
  }
  return {xs, ys, y2s};
}

std::string style_of(harness::Series::Style s, int line_type) {
  const std::string lt = " lt " + std::to_string(line_type);
  switch (s) {
    case harness::Series::Style::lines: return "lines" + lt + " lw 1.5";
    case harness::Series::Style::points: return "points" + lt + " pt 7 ps 0.6";
    case harness::Series::Style::linespoints: return "linespoints" + lt + " lw 1.5 pt 7 ps 0.6";
    case harness::Series::Style::bars: return "boxes" + lt + " fs solid 0.6 border -1";
  }
  return "lines" + lt;
}

// Draws into `file`; line series denser than the figure's `width_px` columns through
// line_envelope(). The data go to gnuplot in binary: it reads inline text data from its pipe a
// byte per system call.
void draw(const harness::Figure& figure, const std::string& terminal, int width_px, const std::filesystem::path& file) {
  std::ostringstream script;
  script << "set terminal " << terminal << "\n"
         << "set output " << quoted(file.string()) << "\n"
         << "set title " << quoted(figure.title) << " noenhanced\n"
         << "set xlabel " << quoted(figure.x_label) << " noenhanced\n"
         << "set ylabel " << quoted(figure.y_label) << " noenhanced\n"
         << "set key noenhanced outside bottom center horizontal\n";
  if (figure.y_ticks.empty()) {
    script << "set grid\n";
  } else {
    // Categories, not numbers: the y axis spans the data exactly, the grid marks only the x
    // values, and the bars that reach the ends of the x range keep off the frame.
    script << "set grid xtics\nset autoscale fix\nset offsets graph 0.03, graph 0.03, 0, 0\nset ytics noenhanced (";
    for (std::size_t i = 0; i < figure.y_ticks.size(); ++i) {
      script << (i ? ", " : "") << quoted(figure.y_ticks[i].second) << " " << figure.y_ticks[i].first;
    }
    script << ")\n";
  }
  if (log_x(figure.axes)) script << "set logscale x\nset format x \"%g\"\n";
  if (log_y(figure.axes)) script << "set logscale y\nset format y \"%g\"\n";
  bool bars = false;
  for (const auto& s : figure.series) bars = bars || s.style == harness::Series::Style::bars;
  if (bars) script << "set boxwidth 0.7 relative\n";

  using Columns = std::tuple<std::vector<double>, std::vector<double>, std::vector<double>>;
  std::vector<Columns> data;
  std::vector<std::string> clauses;
  auto inline_binary = [](const Columns& c) {
    return "'-' binary format='%float64%float64%float64' record=(" + std::to_string(std::get<0>(c).size()) + ")";
  };
  // Every clause gets its line type: gnuplot's own count, except that the pieces of one band
  // (bands of one label) share the first piece's colour and key entry.
  int line_type = 0;
  std::vector<std::pair<std::string, int>> band_types;
  for (const auto& b : figure.bands) {
    auto cols = drawable(b.x, b.lower, b.upper, figure.axes);
    if (std::get<0>(cols).empty()) continue;
    const auto seen = std::find_if(band_types.begin(), band_types.end(), [&](const auto& t) { return t.first == b.label; });
    const bool first_piece = seen == band_types.end();
    if (first_piece) band_types.emplace_back(b.label, ++line_type);
    clauses.push_back(inline_binary(cols) + " using 1:2:3 with filledcurves lt " +
                      std::to_string(first_piece ? line_type : seen->second) + " fs transparent solid 0.25 noborder " +
                      (first_piece ? "title " + quoted(b.label) : std::string("notitle")));
    data.push_back(std::move(cols));
  }
  for (const auto& s : figure.series) {
    auto cols = drawable(s.x, s.y, {}, figure.axes);
    if (std::get<0>(cols).empty()) continue;
    const bool dropped = std::get<0>(cols).size() < std::min(s.x.size(), s.y.size());
    if (s.style == harness::Series::Style::lines) {
      Polyline drawn = line_envelope(std::get<0>(cols), std::get<1>(cols), width_px, log_x(figure.axes));
      std::get<2>(cols) = drawn.y;  // the third column is not plotted for a series
      std::get<0>(cols) = std::move(drawn.x);
      std::get<1>(cols) = std::move(drawn.y);
    }
    clauses.push_back(inline_binary(cols) + " using 1:2 with " + style_of(s.style, ++line_type) + " title " +
                      quoted(s.label + (dropped ? " (non-drawable points omitted)" : "")));
    data.push_back(std::move(cols));
  }
  if (clauses.empty()) {
    script << "set label 1 \"no drawable data\" at graph 0.5, graph 0.5 center\n"
           << "plot [0:1] [0:1] NaN notitle\n";
  } else {
    script << "plot ";
    for (std::size_t i = 0; i < clauses.size(); ++i) script << (i ? ", " : "") << clauses[i];
    script << "\n";
  }

  Gnuplot gp("gnuplot 2>/dev/null");
  gp << script.str();
  for (const auto& cols : data) gp.sendBinary1d(std::make_tuple(std::get<0>(cols), std::get<1>(cols), std::get<2>(cols)));
  gp << "unset output\n";
}

}  // namespace

std::vector<std::filesystem::path> plot_figure(const harness::Figure& figure,
                                               const std::filesystem::path& out_dir,
                                               const PlotOptions& o) {
  std::filesystem::create_directories(out_dir);
  // gnuplot writes each file by name: it draws into the temporary file, renamed when whole.
  io::AtomicFile png(out_dir / (figure.name + ".png"), std::ios::binary);
  io::AtomicFile svg(out_dir / (figure.name + ".svg"), std::ios::binary);
  const std::string font = " font \"Sans," + std::to_string(o.font_size_pt) + "\"";
  draw(figure, "pngcairo size " + std::to_string(o.width_px) + "," + std::to_string(o.height_px) + font, o.width_px,
       png.temporary());
  draw(figure, "svg size " + std::to_string(o.width_px) + "," + std::to_string(o.height_px) + " dynamic" + font, o.width_px,
       svg.temporary());
  for (io::AtomicFile* f : {&png, &svg}) {
    if (std::filesystem::file_size(f->temporary()) == 0) {
      throw std::runtime_error("gnuplot did not write " + f->target().string());
    }
    f->commit();
  }
  return {png.target(), svg.target()};
}

}  // namespace railvv::reports
