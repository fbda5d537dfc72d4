// railvv_independent_track: a deliberately simpler, independent track code that railvv's bench
// judges (docs/external-results.md#worked-example-a-simpler-code), built for the tests only.
//
// What it is: one Euler-Bernoulli rail per rail (no shear deflection, no rotary inertia) closed
// into a ring of N bays on N discrete two-layer supports (pad, half a sleeper, ballast), vertical
// only, both rails loaded in phase, solved in the frequency domain by superposing the free ring's
// closed-form Green's function with the support forces as unknowns (euler_ring.hpp). It shares no
// code with railvv's model/ (it reads the exported decks itself) and uses another method (railvv:
// Timoshenko rails, free-rail modes, the supports' Fourier structure).
//
// What it leaves out, on purpose: shear and rotary inertia (so its bay-scale bending is stiffer than
// the Timoshenko rail's and the bench should say so), lateral bending, torsion, the sleeper's roll,
// curving. A case that asks for anything of that (a lateral receptance) is not run: the program says
// so and writes none of that case's files, rather than fill columns it cannot compute.
//
// Why it exists: to show, with a code whose errors are known in closed form, that the bench's
// external-results route tells a right-but-simpler model from the reference by exactly what its
// physics leaves out (tests/test_independent_model.cpp states the verdicts physics predicts).
//
//   railvv export 'verification/track/*' --out DIR
//   railvv_independent_track DIR        # writes DIR/<case>/*.csv and DIR/manifest.toml
//   railvv bench --results DIR --only 'verification/track/[cps]*'
//
// Exit codes: 0 done (some cases may be not run), 2 bad input (the file and what was expected).
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "euler_ring.hpp"
#include "track_scenario.hpp"

namespace {

using namespace railvv_independent;
namespace fs = std::filesystem;
using cd = std::complex<double>;

// What the p2-resonance request asks for in words (REQUEST.md): a rigid 687.5 kg wheel, the peak in 20-150 Hz.
constexpr double kP2WheelMass_kg = 687.5;
constexpr double kP2From_Hz = 20.0, kP2To_Hz = 150.0;
// The pinned-pinned request's window: 0.7 to 1.3 times the simply supported span's first frequency,
// here this code's own (Euler-Bernoulli) span, where its peak lies.
constexpr double kSpanWindowFrom = 0.7, kSpanWindowTo = 1.3;

// Maximum of g on [lo, hi]: the best of a 600-point grid, then golden sections to 1e-10 relative
// (the requests ask for 1e-6).
double argmax(const std::function<double(double)>& g, double lo, double hi) {
  constexpr int kPoints = 600;
  int best = 0;
  double best_value = -HUGE_VAL;
  for (int i = 0; i < kPoints; ++i) {
    const double v = g(lo + (hi - lo) * i / (kPoints - 1));
    if (v > best_value) best_value = v, best = i;
  }
  const double step = (hi - lo) / (kPoints - 1);
  double a = std::max(lo, lo + (best - 1) * step), b = std::min(hi, lo + (best + 1) * step);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - r * (b - a), x2 = a + r * (b - a), g1 = g(x1), g2 = g(x2);
  while (b - a > 1e-10 * b) {
    if (g1 > g2) b = x2, x2 = x1, g2 = g1, x1 = b - r * (b - a), g1 = g(x1);
    else a = x1, x1 = x2, g1 = g2, x2 = a + r * (b - a), g2 = g(x2);
  }
  return 0.5 * (a + b);
}

bool starts_with(const std::string& s, const std::string& start) { return s.rfind(start, 0) == 0; }
bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// Where a column's receptance is taken, from its name.
std::optional<LoadPoint> load_point(const std::string& header) {
  if (starts_with(header, "mid_span_")) return LoadPoint::mid_span;
  if (starts_with(header, "over_sleeper_")) return LoadPoint::over_support;
  return std::nullopt;
}

// The value of a one-row column, or none when this code cannot give it.
using OneValue = std::function<double(const EulerRingTrack&)>;
std::optional<OneValue> one_value(const std::string& header) {
  if (header == "mid_span_peak_Hz" || header == "over_sleeper_antiresonance_Hz") {
    const LoadPoint at = *load_point(header);
    const double sign = header == "mid_span_peak_Hz" ? 1.0 : -1.0;  // peak, trough
    return [at, sign](const EulerRingTrack& t) {
      const double f_span = simply_supported_span_Hz(t);
      return argmax([&](double f) { return sign * std::abs(receptance_m_per_N(t, at, f)); },
                    kSpanWindowFrom * f_span, kSpanWindowTo * f_span);
    };
  }
  if (header == "p2_mid_span_Hz" || header == "p2_over_sleeper_Hz") {
    const LoadPoint at = *load_point(header.substr(3));
    return [at](const EulerRingTrack& t) {
      return argmax([&](double f) {
        const double w = 2.0 * std::numbers::pi * f;
        return 1.0 / std::abs(receptance_m_per_N(t, at, f) - 1.0 / (kP2WheelMass_kg * w * w));
      }, kP2From_Hz, kP2To_Hz);
    };
  }
  if (header == "mid_span_static_receptance_m_per_N" || header == "over_sleeper_static_receptance_m_per_N") {
    const LoadPoint at = *load_point(header);
    return [at](const EulerRingTrack& t) { return static_receptance_m_per_N(t, at); };
  }
  return std::nullopt;
}

// A grid column: the real or imaginary part of a vertical point receptance.
struct GridColumn {
  LoadPoint at;
  bool real;
  double of(cd mid_span, cd over_support) const {
    const cd a = at == LoadPoint::mid_span ? mid_span : over_support;
    return real ? a.real() : a.imag();
  }
};
std::optional<GridColumn> grid_column(const std::string& header) {
  const bool real = ends_with(header, "_vertical_real_m_per_N"), imag = ends_with(header, "_vertical_imag_m_per_N");
  const std::optional<LoadPoint> at = load_point(header);
  if (!(real || imag) || !at) return std::nullopt;
  return GridColumn{*at, real};
}

// The requested grid, both ends exact: f_i = from (to/from)^(i/(n-1)) or from + i (to-from)/(n-1).
std::vector<double> grid_of(const nlohmann::json& grid) {
  const double from = grid.at("from"), to = grid.at("to");
  const int n = grid.at("points");
  const bool log = grid.at("spacing") == "logarithmic";
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    f[i] = log ? from * std::pow(to / from, s) : from + s * (to - from);
  }
  f.front() = from, f.back() = to;
  return f;
}

// Why this code cannot give a file of the request ("" when it can).
std::string cannot_give(const nlohmann::json& file) {
  for (const auto& column : file.at("columns")) {
    const std::string header = column.at("header");
    const bool ok = file.at("rows") == "one" ? one_value(header).has_value()
                                             : header == file.at("grid").at("column") || grid_column(header).has_value();
    if (!ok)
      return std::string(file.at("name")) + " asks for '" + header + "', which a vertical Euler-Bernoulli code does not give";
  }
  return "";
}

void write_file(const fs::path& case_dir, const nlohmann::json& file) {
  const EulerRingTrack t = read_track_scenario(case_dir / std::string(file.at("scenario")));
  std::ofstream out(case_dir / std::string(file.at("name")));
  out << std::setprecision(17);
  const auto& columns = file.at("columns");
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << std::string(columns[c].at("header"));
  out << "\n";
  if (file.at("rows") == "one") {
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << (*one_value(columns[c].at("header")))(t);
    out << "\n";
    return;
  }
  std::vector<GridColumn> grid_columns;
  bool mid_span = false, over_support = false;  // which receptances the rows need
  for (std::size_t c = 1; c < columns.size(); ++c) {
    grid_columns.push_back(*grid_column(columns[c].at("header")));
    (grid_columns.back().at == LoadPoint::mid_span ? mid_span : over_support) = true;
  }
  for (double f : grid_of(file.at("grid"))) {
    const cd a_mid = mid_span ? receptance_m_per_N(t, LoadPoint::mid_span, f) : cd{};
    const cd a_over = over_support ? receptance_m_per_N(t, LoadPoint::over_support, f) : cd{};
    out << f;
    for (const GridColumn& c : grid_columns) out << "," << c.of(a_mid, a_over);
    out << "\n";
  }
}

void write_manifest(const fs::path& dir) {
  std::ofstream(dir / "manifest.toml")
      << "code = \"railvv_independent_track\"\n"
         "version = \"1\"\n"
         "run_by = \"railvv tests (tests/independent_model)\"\n"
         "notes = \"Euler-Bernoulli rail ring on discrete pad-sleeper-ballast supports, vertical only; receptance "
         "by superposition of the free ring's Green's function, support forces solved directly\"\n";
}

// One case folder: its files when this code can give them all, else a line saying why not.
void run_request(const fs::path& case_dir, const nlohmann::json& request) {
  const std::string id = request.at("case");
  for (const auto& file : request.at("files")) {
    const std::string why = cannot_give(file);
    if (!why.empty()) {
      std::cout << "not run: " << id << ": " << why << "\n";
      return;
    }
  }
  for (const auto& file : request.at("files")) write_file(case_dir, file);
  std::cout << "ran: " << id << "\n";
}

// A request that does not read as railvv export writes it is bad input naming its file.
void run_case(const fs::path& case_dir) {
  const fs::path file = case_dir / "request.json";
  try {
    run_request(case_dir, nlohmann::json::parse(std::ifstream(file)));
  } catch (const nlohmann::json::exception& e) {
    throw BadInput(file.string() + ": " + e.what() + " (expected the request railvv export writes)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: railvv_independent_track EXPORT_DIR   (a folder written by railvv export)\n";
    return 2;
  }
  const fs::path dir = argv[1];
  try {
    if (!fs::is_directory(dir)) throw BadInput(dir.string() + ": not a folder (expected railvv export's folder)");
    std::vector<fs::path> cases;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
      if (entry.path().filename() == "request.json") cases.push_back(entry.path().parent_path());
    if (cases.empty()) throw BadInput(dir.string() + ": no request.json below it (expected railvv export's folder)");
    std::sort(cases.begin(), cases.end());
    for (const fs::path& c : cases) run_case(c);
    write_manifest(dir);
  } catch (const BadInput& e) {
    std::cerr << "railvv_independent_track: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
