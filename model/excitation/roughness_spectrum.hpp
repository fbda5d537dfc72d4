// A roughness spectrum in one-third-octave bands of wavelength: the rms height in each band.
// Three sources, each validated with an error naming the file and row:
//
//   auto iso = excitation::read_band_spectrum("references/excitation/iso3095_rail_roughness_limit.csv");
//   auto user = excitation::read_band_spectrum("my_bands.csv");      // same format, see below
//   auto measured = excitation::spectrum_of_profile("profile.csv", 0.003, 0.40);  // from heights
//
// Band-spectrum CSV ('#' lines are comments): a wavelength column, `wavelength_cm` or
// `wavelength_m`, strictly monotonic (either direction), and a level column, `L_dB_re_1um` (dB re
// 1 um rms in band) or `rms_m` (>= 0). Profile CSV: `distance_m,height_m`, distance strictly
// increasing and uniformly sampled (0.1 % tolerance), at least as long as the longest wavelength
// asked for.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/io/input_error.hpp"

namespace railvv::excitation {

class DataError : public InputError {
 public:
  using InputError::InputError;
};

struct BandSpectrum {
  std::vector<double> wavelength_m;  // band centres (nominal), ordered as in the source
  std::vector<double> rms_m;         // rms height in each band
  std::string source;

  double level_dB_re_1um(std::size_t band) const;
  std::string summary() const;
};

BandSpectrum read_band_spectrum(const std::filesystem::path& file);

// Third-octave analysis of a measured height profile, bands from shortest to longest wavelength.
BandSpectrum spectrum_of_profile(const std::filesystem::path& file, double shortest_wavelength_m,
                                 double longest_wavelength_m);

}  // namespace railvv::excitation
