// The profile targets' common part: one profile file format (chosen by its extension, as
// geometry::read_profile does) read as the given kinds, each through the checks and the grid fit;
// geometry::ProfileError is the documented outcome of a bad profile.
//
//   extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
//     return railvv::fuzz::read_profile_file(data, size, ".prw", {geometry::ProfileKind::wheel});
//   }
#pragma once

#include <initializer_list>

#include "fuzz/fuzz_reader.hpp"
#include "model/geometry/profile_io.hpp"

namespace railvv::fuzz {

inline int read_profile_file(const std::uint8_t* data, std::size_t size, std::string_view extension,
                             std::initializer_list<geometry::ProfileKind> kinds) {
  return read_file<geometry::ProfileError>(data, size, extension, [&](const std::filesystem::path& p) {
    for (const geometry::ProfileKind kind : kinds) {
      accept<geometry::ProfileError>([&] { geometry::read_profile(p, kind); });
    }
  });
}

}  // namespace railvv::fuzz
