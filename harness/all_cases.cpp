#include "harness/all_cases.hpp"

#include "calibration/track_calibration_cases.hpp"
#include "validation/coupled_cases.hpp"
#include "validation/excitation_cases.hpp"
#include "validation/roughness_cases.hpp"
#include "verification/contact_cases.hpp"
#include "verification/excitation_cases.hpp"
#include "verification/simulation_cases.hpp"
#include "verification/simulation_energy_cases.hpp"
#include "verification/sleeper_passing_cases.hpp"
#include "verification/fast_path_cases.hpp"
#include "verification/flat_impact_cases.hpp"
#include "verification/track_cases.hpp"
#include "verification/wheelset_cases.hpp"
#include "verification/wheelset_cutoff_cases.hpp"
#include "verification/wheelset_receptance_cases.hpp"

namespace railvv::harness {

CaseRegistry all_cases() {
  CaseRegistry registry;
  verification::add_excitation_cases(registry);
  verification::add_contact_cases(registry);
  verification::add_track_cases(registry);
  verification::add_wheelset_cases(registry);
  verification::add_wheelset_receptance_cases(registry);
  verification::add_wheelset_cutoff_cases(registry);
  verification::add_simulation_cases(registry);
  verification::add_simulation_energy_cases(registry);
  verification::add_fast_path_cases(registry);
  verification::add_sleeper_passing_cases(registry);
  verification::add_flat_impact_cases(registry);
  calibration_cases::add_track_calibration_cases(registry);
  validation::add_coupled_cases(registry);
  validation::add_excitation_cases(registry);
  validation::add_roughness_cases(registry);
  return registry;
}

}  // namespace railvv::harness
