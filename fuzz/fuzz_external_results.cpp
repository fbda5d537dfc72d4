// Fuzz target: another code's results file as `railvv bench --results` reads it
// (bench/external_results.hpp), against a grid request (a receptance on 50-1500 Hz, 300 log
// points, as verification/track/continuous-limit asks) and a one-row request; InputError, naming
// the file, line and column, is the documented outcome of a bad file.
//   ./railvv fuzz external_results
#include "bench/external_results.hpp"
#include "fuzz/fuzz_reader.hpp"
#include "model/io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv::harness;
  static const ResultsFile grid{"receptance.csv",
                                "track.toml",
                                "a row per frequency",
                                {{"f", "Hz", "Hz", "frequency"},
                                 {"mid_span_vertical_real", "m_per_N", "m/N", "real part"},
                                 {"mid_span_vertical_imag", "m_per_N", "m/N", "imaginary part"}},
                                ResultsGrid{ResultsGrid::Spacing::logarithmic, 50.0, 1500.0, 300}};
  static const ResultsFile one_row{"peaks.csv",
                                   "track.toml",
                                   "one row",
                                   {{"mid_span_peak", "Hz", "Hz", "a peak"},
                                    {"over_sleeper_antiresonance", "Hz", "Hz", "an anti-resonance"}}};
  return railvv::fuzz::read_file<railvv::InputError>(data, size, ".csv", [](const std::filesystem::path& p) {
    read_results_file(p, grid);
    read_results_file(p, one_row);
  });
}
