// Fuzz target: measured track data as `railvv calibrate track --data` reads it: the kind from the
// header, then the receptance or decay-rate reader; calibration::MeasuredDataError is the documented
// outcome of a bad file.
//   ./railvv fuzz measured_data
#include "fuzz/fuzz_reader.hpp"
#include "model/calibration/measured_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv::calibration;
  return railvv::fuzz::read_file<MeasuredDataError>(data, size, ".csv", [](const std::filesystem::path& p) {
    const FrequencyLimits limits;
    if (measured_data_kind(p) == MeasuredDataKind::receptance) {
      read_receptance_csv(p, limits);
    } else {
      read_decay_csv(p, limits);
    }
  });
}
