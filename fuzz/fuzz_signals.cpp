// Fuzz target: a signals CSV as `railvv spectrum` reads it, through simulation::Signals::read_csv
// and the sample rate of its time base; simulation::SignalsFileError is the documented outcome of
// a bad file.
//   ./railvv fuzz signals
#include "fuzz/fuzz_reader.hpp"
#include "model/simulation/signals.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv::simulation;
  return railvv::fuzz::read_file<SignalsFileError>(data, size, ".csv", [](const std::filesystem::path& p) {
    const Signals s = Signals::read_csv(p);
    if (s.samples() >= 2) s.sample_rate_Hz();
  });
}
