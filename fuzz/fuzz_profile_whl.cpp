// Fuzz target: a MiniProf .whl wheel profile through geometry::read_profile (fuzz_profile.hpp).
//   ./railvv fuzz profile_whl
#include "fuzz/fuzz_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using railvv::geometry::ProfileKind;
  return railvv::fuzz::read_profile_file(data, size, ".whl", {ProfileKind::wheel});
}
