// Fuzz target: a check table (references/<case id>.csv) through references::read_check_table;
// references::ReferenceError is the documented outcome of a bad table.
//   ./railvv fuzz check_table
#include "fuzz/fuzz_reader.hpp"
#include "references/check_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace railvv;
  return fuzz::read_file<references::ReferenceError>(data, size, ".csv", [](const std::filesystem::path& p) {
    references::read_check_table(p);
  });
}
