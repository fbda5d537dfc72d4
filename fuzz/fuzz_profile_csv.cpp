// Fuzz target: a .csv profile (y_m,z_m or y_mm,z_mm), read as a wheel and as a rail, through
// geometry::read_profile (fuzz_profile.hpp).
//   ./railvv fuzz profile_csv
#include "fuzz/fuzz_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using railvv::geometry::ProfileKind;
  return railvv::fuzz::read_profile_file(data, size, ".csv", {ProfileKind::wheel, ProfileKind::rail});
}
