// The wheel-rail contact's verification cases (docs/modelling.md#contact), ids
// verification/contact/<name>: profiles, geometry, flange-jump, hertz, creep, conicity.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {

void add_contact_cases(harness::CaseRegistry& registry);

}  // namespace railvv::verification
