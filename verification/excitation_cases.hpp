// Verification of the excitation and signal layers: third-octave analysis against sines of known
// amplitude, and random roughness realisations (eq. 42) against the ISO 3095 band levels.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_excitation_cases(harness::CaseRegistry& registry);
}
