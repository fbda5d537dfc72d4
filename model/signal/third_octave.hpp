// One-third-octave bands (IEC 61260-1, base 10) and band levels of a sampled signal.
//
// Exact mid-band values are 10^(x/10) (x integer) times the unit: Hz for time signals, cycles/m
// for spatial ones (a roughness band "6.3 cm" is x = 12: 1/0.063 m = 15.85 /m). Band edges are
// the mid-band value times 10^(±1/20).
//
//   auto bands = signal::third_octave_bands(20.0, 5000.0);         // centres in [20, 5000] Hz
//   auto ms = signal::band_mean_square(force_N, 1.0 / dt_s, bands);  // N² per band
//   double L = signal::level_dB(ms[k], 1e3);                        // dB re 1 kN
//
// Band mean squares come from the one-sided periodogram of the whole record with a Hann window
// scaled to preserve power, so a sine of amplitude A at a band centre gives A²/2 in that band.
#pragma once

#include <string>
#include <vector>

namespace railvv::signal {

struct ThirdOctaveBand {
  int index = 0;           // x in 10^(x/10)
  double centre = 0.0;     // exact mid-band value
  double lower = 0.0;
  double upper = 0.0;
  double nominal() const;  // IEC nominal value (1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10 series)
};

// The band of index x (centre 10^(x/10)). The wavelength band of a wavenumber band x is -x.
ThirdOctaveBand third_octave_band(int index);
// Bands whose centre lies in [lowest, highest], inclusive to 1.4 % so that nominal limits
// (20 Hz for the exact 19.95 Hz) select their band.
std::vector<ThirdOctaveBand> third_octave_bands(double lowest, double highest);
// The band that contains a value (its index x = round(10 log10(value))).
ThirdOctaveBand band_containing(double value);

// Mean square of `samples` in each band; `sample_rate` in samples per unit (Hz or 1/m).
// Needs at least 2 samples; bands above Nyquist receive 0.
std::vector<double> band_mean_square(const std::vector<double>& samples, double sample_rate,
                                     const std::vector<ThirdOctaveBand>& bands);

// 10 log10(mean_square / reference²); -inf for a zero mean square.
double level_dB(double mean_square, double reference);

}  // namespace railvv::signal
