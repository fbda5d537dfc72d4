// Verification of the coupled simulation (docs/modelling.md#steady-state-first): the steady state's
// equilibrium against the closed-form load balance, and the integrator's convergence in the time
// step on the wheel-flat impact.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_simulation_cases(harness::CaseRegistry& registry);
}
