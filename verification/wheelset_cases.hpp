// The verification cases of the flexible rotating wheelset (ids verification/wheelset/...): mass and
// inertia against the exact polygon integrals, rigid-body modes, mesh convergence (with mode-shape
// figures), a free-free cylinder against closed forms, the structure of the eq. (26) matrices,
// gyroscopic splitting, energy conservation in a constant curve, and the rigid option. References
// and tolerances: references/verification/wheelset/<name>.csv.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_wheelset_cases(harness::CaseRegistry& registry);
}
