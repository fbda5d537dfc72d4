// Fuzz target: a wheelset meridian half-section CSV ([wheelset] section) through
// geometry::read_wheelset_section and its exact integrals; geometry::SectionError is the
// documented outcome of a bad section.
//   ./railvv fuzz wheelset_section
#include "fuzz/fuzz_reader.hpp"
#include "model/geometry/wheelset_section.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv::geometry;
  return railvv::fuzz::read_file<SectionError>(data, size, ".csv", [](const std::filesystem::path& p) {
    read_wheelset_section(p).integrals(7850.0);
  });
}
