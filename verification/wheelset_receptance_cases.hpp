// The verification cases of the wheelset's receptance at its contact points (ids
// verification/wheelset/receptance-...): the modal sum against a direct harmonic FE solve (their
// difference the static residual of the modes above the cut-off), the rigid option against the
// rigid-body closed form, and the n >= 1 peaks at speed against the split eigenfrequencies, with the
// figures of the default wheelset's point receptances around the 694 Hz corrugation frequency.
// References and tolerances: references/verification/wheelset/receptance-*.csv.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_wheelset_receptance_cases(harness::CaseRegistry& registry);
}
