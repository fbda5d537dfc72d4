#include "model/excitation/roughness_spectrum.hpp"

#include <libfccp/csv.h>

#include <cmath>
#include <sstream>

#include "model/parsing/parse_number.hpp"
#include "model/signal/third_octave.hpp"

namespace railvv::excitation {

namespace {

using Reader = io::CSVReader<4, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                             io::single_and_empty_line_comment<'#'>>;

[[noreturn]] void fail(const std::filesystem::path& file, long line, const std::string& what) {
  throw DataError(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

double number(const std::filesystem::path& file, long line, const std::string& text, const char* column) {
  const std::optional<double> v = parsing::parse_finite(text);
  if (!v) fail(file, line, std::string("column '") + column + "': expected a finite number, got \"" + text + "\"");
  return *v;
}

template <class F>
void with_csv(const std::filesystem::path& file, F&& body) {
  if (!std::filesystem::is_regular_file(file)) fail(file, 0, "file not found");
  try {
    body();
  } catch (const io::error::base& e) {
    fail(file, 0, e.what());
  }
}

}  // namespace

double BandSpectrum::level_dB_re_1um(std::size_t band) const {
  return 20.0 * std::log10(rms_m[band] / 1e-6);
}

std::string BandSpectrum::summary() const {
  std::ostringstream s;
  s << wavelength_m.size() << " third-octave bands from " << source;
  return s.str();
}

BandSpectrum read_band_spectrum(const std::filesystem::path& file) {
  BandSpectrum out;
  out.source = file.string();
  with_csv(file, [&] {
    Reader csv(file.string());
    csv.read_header(io::ignore_missing_column | io::ignore_extra_column, "wavelength_cm", "wavelength_m",
                    "L_dB_re_1um", "rms_m");
    const bool cm = csv.has_column("wavelength_cm"), m = csv.has_column("wavelength_m");
    const bool db = csv.has_column("L_dB_re_1um"), rms = csv.has_column("rms_m");
    if (cm == m) fail(file, 1, "expected exactly one wavelength column, wavelength_cm or wavelength_m");
    if (db == rms) fail(file, 1, "expected exactly one level column, L_dB_re_1um or rms_m");
    std::string w_cm, w_m, level, amplitude;
    while (csv.read_row(w_cm, w_m, level, amplitude)) {
      const long line = static_cast<long>(csv.get_file_line());
      auto number = [&](const std::string& text, const char* column) { return excitation::number(file, line, text, column); };
      const double wavelength = cm ? number(w_cm, "wavelength_cm") * 1e-2 : number(w_m, "wavelength_m");
      if (!(wavelength > 0.0)) fail(file, line, "wavelength must be > 0");
      double r = 0.0;
      if (db) {
        r = 1e-6 * std::pow(10.0, number(level, "L_dB_re_1um") / 20.0);
        if (!std::isfinite(r)) fail(file, line, "column 'L_dB_re_1um': " + level + " dB re 1 um gives no finite rms");
      } else {
        r = number(amplitude, "rms_m");
        if (r < 0.0) fail(file, line, "column 'rms_m': an amplitude must be >= 0, got " + amplitude);
      }
      const std::size_t n = out.wavelength_m.size();
      if (n >= 2 && (wavelength - out.wavelength_m[n - 1]) * (out.wavelength_m[n - 1] - out.wavelength_m[n - 2]) <= 0.0) {
        fail(file, line, "wavelengths must be strictly monotonic");
      }
      if (n == 1 && wavelength == out.wavelength_m[0]) fail(file, line, "wavelengths must be strictly monotonic");
      out.wavelength_m.push_back(wavelength);
      out.rms_m.push_back(r);
    }
  });
  if (out.wavelength_m.empty()) fail(file, 0, "no bands");
  return out;
}

BandSpectrum spectrum_of_profile(const std::filesystem::path& file, double shortest_wavelength_m,
                                 double longest_wavelength_m) {
  if (!(shortest_wavelength_m > 0.0) || !(longest_wavelength_m > shortest_wavelength_m)) {
    throw DataError(file.string() + ": need 0 < shortest wavelength < longest wavelength");
  }
  std::vector<double> x, z;
  with_csv(file, [&] {
    io::CSVReader<2, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                  io::single_and_empty_line_comment<'#'>>
        csv(file.string());
    csv.read_header(io::ignore_extra_column, "distance_m", "height_m");
    // Cells are read as text: fccp's own number parser reads an empty cell as 0 and loops for
    // ever on an exponent of -2^31.
    std::string d_text, h_text;
    while (csv.read_row(d_text, h_text)) {
      const long line = static_cast<long>(csv.get_file_line());
      const double d = number(file, line, d_text, "distance_m"), h = number(file, line, h_text, "height_m");
      if (!x.empty() && d <= x.back()) fail(file, line, "distance_m must be strictly increasing");
      if (x.size() >= 2) {
        const double step = x[1] - x[0];
        if (std::abs((d - x.back()) - step) > 1e-3 * step) {
          fail(file, line, "the profile must be uniformly sampled (step " + std::to_string(step) + " m)");
        }
      }
      x.push_back(d);
      z.push_back(h);
    }
  });
  if (x.size() < 8) fail(file, 0, "a profile needs at least 8 points");
  const double step = x[1] - x[0];
  const double length = x.back() - x.front() + step;
  if (length < longest_wavelength_m) {
    fail(file, 0, "the profile is " + std::to_string(length) + " m long, shorter than the longest wavelength asked for (" +
                      std::to_string(longest_wavelength_m) + " m)");
  }
  if (2.0 * step > shortest_wavelength_m) {
    fail(file, 0, "sampling step " + std::to_string(step) + " m cannot resolve the shortest wavelength " +
                      std::to_string(shortest_wavelength_m) + " m (needs step <= half of it)");
  }
  const auto bands = signal::third_octave_bands(1.0 / longest_wavelength_m, 1.0 / shortest_wavelength_m);
  const auto ms = signal::band_mean_square(z, 1.0 / step, bands);
  BandSpectrum out;
  out.source = file.string() + " (third-octave analysis)";
  for (std::size_t b = bands.size(); b-- > 0;) {
    out.wavelength_m.push_back(signal::third_octave_band(-bands[b].index).nominal());
    out.rms_m.push_back(std::sqrt(ms[b]));
  }
  return out;
}

}  // namespace railvv::excitation
