// Fuzz target: a rail cross-section CSV ([track] rail = "FILE.csv", key,value,unit,source rows)
// through track::RailSection::load, which documents std::runtime_error naming the file and row.
//   ./railvv fuzz rail_section
#include "fuzz/fuzz_reader.hpp"
#include "model/track/rail_section.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv;
  return fuzz::read_file<std::runtime_error>(data, size, ".csv", [](const std::filesystem::path& p) {
    track::RailSection::load(p);
  });
}
