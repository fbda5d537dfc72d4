// Validation of the coupled simulation under random rail roughness against the paper's Section 5.2
// (Figs. 5-9; docs/modelling.md#corrugation-and-roughness): the extreme vertical forces relative to
// the steady state, over several seeds, and the third-octave band spectra of the vertical force for
// the flexible and the rigid wheelset. Its deck is validation/cases/curve-random-roughness.toml. A
// long run: not quick.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::validation {
void add_roughness_cases(harness::CaseRegistry& registry);
}
