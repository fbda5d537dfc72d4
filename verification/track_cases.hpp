// The verification cases of the cyclic track (ids verification/track/...): dispersion and
// orthonormality of the free rail, pinned-pinned frequency, continuous-support limit, static
// deflection, P2 resonance, modal truncation, sleeper-passing frequency. References and tolerances:
// references/verification/track/<name>.csv.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_track_cases(harness::CaseRegistry& registry);
}
