// Validation of the coupled simulation under rail corrugation against the paper's Section 5.1
// (docs/modelling.md#corrugation-and-roughness): the harmonics of the contact force and the
// rigid/flexible difference. Long runs.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::validation {
void add_excitation_cases(harness::CaseRegistry& registry);
}
