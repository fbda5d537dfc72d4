// Verification of the signal layer (ids verification/signal/...): third-octave analysis against
// sines of known amplitude.
#include "bench/case.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/number_format.hpp"
#include "model/signal/third_octave.hpp"

namespace railvv::verification {

namespace {

harness::Outcome third_octave_of_sines(const harness::CaseContext&) {
  // A sine of amplitude A whose frequency is a band's exact centre must read 20 log10(A/√2) in
  // that band and leave the neighbours near empty, for every band of the paper's 20 Hz - 5 kHz.
  const double fs = 20480.0, amplitude = 1.7;
  const std::size_t n = 1 << 16;
  const auto bands = signal::third_octave_bands(20.0, 5000.0);
  double worst_in_band = 0.0, worst_leak = -INFINITY;
  harness::Table table{"bands", "Band level of a sine at each band centre", {"centre_Hz", "level_dB", "closed_form_dB"}, {}};
  const double closed_form = signal::level_dB(amplitude * amplitude / 2.0, 1.0);
  std::vector<double> x(n);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    for (std::size_t i = 0; i < n; ++i) x[i] = amplitude * std::cos(2 * M_PI * bands[b].centre * i / fs);
    const auto ms = signal::band_mean_square(x, fs, bands);
    const double level = signal::level_dB(ms[b], 1.0);
    worst_in_band = std::max(worst_in_band, std::abs(level - closed_form));
    for (std::size_t o = 0; o < bands.size(); ++o) {
      if (o != b && ms[o] > 0) worst_leak = std::max(worst_leak, signal::level_dB(ms[o], 1.0) - level);
    }
    table.rows.push_back({harness::format_fixed(bands[b].nominal(), 1), harness::format_fixed(level, 4), harness::format_fixed(closed_form, 4)});
  }
  harness::Outcome out;
  out.measure("worst_band_level_error_dB", worst_in_band);
  out.report("worst_leakage_to_other_bands_dB", worst_leak, "dB");
  out.add_table(std::move(table));
  return out;
}

}  // namespace

harness::CaseTable signal_cases() {
  return {
      {"verification/signal/third-octave-sines",
       "Third-octave analysis (IEC 61260 base 10) of sines at every band centre, 20 Hz - 5 kHz",
       true, third_octave_of_sines},
  };
}

}  // namespace railvv::verification
