// The verification case verification/wheelset/cutoff-convergence: the wheelset's 694 Hz point
// receptance at the outer tread and the coupled corrugation force (validation/cases/
// curve-corrugation.toml, fast integrator) against the modal cut-off wheelset.max_frequency_Hz
// (2, 3, 4.3, 6 kHz), with the shapes at the contact point (contact_shape = "point", the paper's)
// and averaged over the Hertz ellipse ("patch"). References and tolerances:
// references/verification/wheelset/cutoff-convergence.csv.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::verification {
void add_wheelset_cutoff_cases(harness::CaseRegistry& registry);
}
