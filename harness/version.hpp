// The version of the bench that a run records (sweep.json, results): `git describe --always
// --dirty` of the source tree at build time, or "unknown" outside a git checkout. The build
// regenerates it (cmake/version.cmake) whenever it changes.
#pragma once

namespace railvv::harness {

extern const char* const kVersion;

}  // namespace railvv::harness
