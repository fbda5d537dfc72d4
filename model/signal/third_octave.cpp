#include "model/signal/third_octave.hpp"


#include <cmath>
#include <stdexcept>

#include "model/signal/spectrum.hpp"

namespace railvv::signal {

double ThirdOctaveBand::nominal() const {
  static constexpr double kSeries[10] = {1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0};
  const int decade = static_cast<int>(std::floor(index / 10.0));
  const int step = index - 10 * decade;
  return kSeries[step] * std::pow(10.0, decade);
}

ThirdOctaveBand third_octave_band(int x) {
  ThirdOctaveBand b;
  b.index = x;
  b.centre = std::pow(10.0, x / 10.0);
  b.lower = b.centre * std::pow(10.0, -1.0 / 20.0);
  b.upper = b.centre * std::pow(10.0, 1.0 / 20.0);
  return b;
}

std::vector<ThirdOctaveBand> third_octave_bands(double lowest, double highest) {
  if (!(lowest > 0.0) || !(highest >= lowest)) {
    throw std::invalid_argument("third_octave_bands: need 0 < lowest <= highest");
  }
  std::vector<ThirdOctaveBand> out;
  const int first = static_cast<int>(std::ceil(10.0 * std::log10(lowest) - 0.06));
  const int last = static_cast<int>(std::floor(10.0 * std::log10(highest) + 0.06));
  for (int x = first; x <= last; ++x) out.push_back(third_octave_band(x));
  return out;
}

ThirdOctaveBand band_containing(double value) {
  if (!(value > 0.0)) throw std::invalid_argument("band_containing: value must be > 0");
  return third_octave_band(static_cast<int>(std::lround(10.0 * std::log10(value))));
}

std::vector<double> band_mean_square(const std::vector<double>& samples, double sample_rate,
                                     const std::vector<ThirdOctaveBand>& bands) {
  const std::size_t n = samples.size();
  if (n < 2) throw std::invalid_argument("band_mean_square: need at least 2 samples");
  const PowerSpectrum p = periodogram(samples, sample_rate);
  std::vector<double> out(bands.size(), 0.0);
  for (std::size_t k = 0; k < p.frequency.size(); ++k) {
    for (std::size_t b = 0; b < bands.size(); ++b) {
      if (p.frequency[k] >= bands[b].lower && p.frequency[k] < bands[b].upper) out[b] += p.mean_square[k];
    }
  }
  return out;
}

double level_dB(double mean_square, double reference) {
  return 10.0 * std::log10(mean_square / (reference * reference));
}

}  // namespace railvv::signal
