// The track calibration cases, ids calibration/track/<name>:
//   identifiability  synthetic receptances (Table 1 + 5 % noise) fitted from 50 %-off guesses
//   round-trip       the fitted deck, written and read back, reproduces the data within the noise
//   bad-data         faulty measured-data files are rejected naming the file and the line
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::calibration_cases {

void add_track_calibration_cases(harness::CaseRegistry& registry);

}  // namespace railvv::calibration_cases
