// Verification of the fast integration path (docs/modelling.md#fast-path): it follows the reference
// path (the paper-faithful substructured equations with central differences) through the wheel-flat
// impact.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_fast_path_cases(harness::CaseRegistry& registry);
}
