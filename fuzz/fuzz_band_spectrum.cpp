// Fuzz target: a roughness band-spectrum CSV ([excitation] spectrum / wheel_spectrum) through
// excitation::read_band_spectrum; excitation::DataError is the documented outcome of a bad file.
//   ./railvv fuzz band_spectrum
#include "fuzz/fuzz_reader.hpp"
#include "model/excitation/roughness_spectrum.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv::excitation;
  return railvv::fuzz::read_file<DataError>(data, size, ".csv", [](const std::filesystem::path& p) {
    read_band_spectrum(p);
  });
}
