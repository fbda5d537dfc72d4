// Reads an exported track scenario (railvv export: a TOML deck with every [track] key written
// out, keys as docs/deck-reference.md, and the rail section CSV it names) into the independent
// code's EulerRingTrack. It reads the keys a vertical Euler-Bernoulli ring needs and accepts, unused,
// those that only railvv's model uses; any other key, a missing one or a value of the wrong kind is a
// BadInput naming the file, the line or key, and what was expected.
//
//   try { const EulerRingTrack t = read_track_scenario(dir / "track.toml"); ... }
//   catch (const BadInput& e) { std::cerr << e.what() << "\n"; return 2; }
#pragma once

#include <filesystem>
#include <stdexcept>

#include "euler_ring.hpp"

namespace railvv_independent {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

EulerRingTrack read_track_scenario(const std::filesystem::path& deck);

}  // namespace railvv_independent
