// Verification of the coupled simulation against two conservation/linear-theory closed forms
// (docs/modelling.md#incremental-penetration): the total mechanical energy of an undamped,
// frictionless free vibration of the standing wheelset on the track
// (verification/simulation/energy), and the dynamic contact force of a tiny harmonic rail
// irregularity against the receptance coupling of wheelset, Hertz spring and track
// (verification/simulation/linear-limit).
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_simulation_energy_cases(harness::CaseRegistry& registry);
}
