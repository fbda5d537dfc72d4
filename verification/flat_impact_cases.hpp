// Verification of the wheel flat's impact: the first loss of contact and the impact peak in the
// limit of a rigid track against an independent small model (verification/flat_impact_reference.hpp),
// and the impact peak over the positions of a sleeper bay, swept by the flat's angle and by the
// start position, which must agree. References and tolerances:
// references/verification/simulation/flat-impact-rigid-track.csv and flat-bay-position.csv.
#pragma once

#include "harness/case_registry.hpp"

namespace railvv::verification {
void add_flat_impact_cases(harness::CaseRegistry& registry);
}
