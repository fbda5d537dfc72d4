// Fuzz target: a measured roughness profile CSV ([excitation] profile, distance_m,height_m)
// through excitation::spectrum_of_profile over the deck's default wavelength range;
// excitation::DataError is the documented outcome of a bad file.
//   ./railvv fuzz roughness_profile
#include "fuzz/fuzz_reader.hpp"
#include "model/excitation/excitation.hpp"
#include "model/excitation/roughness_spectrum.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv::excitation;
  return railvv::fuzz::read_file<DataError>(data, size, ".csv", [](const std::filesystem::path& p) {
    const ExcitationOptions o;
    spectrum_of_profile(p, o.shortest_wavelength_m, o.longest_wavelength_m);
  });
}
