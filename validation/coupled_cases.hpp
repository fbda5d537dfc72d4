// Validation of the coupled wheelset-track simulation against the paper's Section 5:
// the boundary calibration against Table 2 and the wheel-flat impact on tangent track (Fig. 13).
// Their decks live in validation/cases/. Long runs: none is quick.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::validation {
void add_coupled_cases(harness::CaseRegistry& registry);
}
