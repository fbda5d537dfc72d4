// Verification of the sleeper-passing contact force on smooth tangent track: the coupled model's
// force at V / d and its harmonics against an independent frequency-domain estimate (the unsprung
// mass on the linearised Hertz spring over the periodic track's receptance as it varies along the
// bay; verification/sleeper_passing_force.hpp). References and tolerances:
// references/verification/simulation/sleeper-passing-force.csv.
#pragma once

#include "harness/case_registry.hpp"

namespace railvv::verification {
void add_sleeper_passing_cases(harness::CaseRegistry& registry);
}
