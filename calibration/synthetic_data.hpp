// Synthetic "measured" receptances for the calibration cases and benchmarks: the track model's
// own receptance at known parameters, times seeded complex log-normal noise
//     D = H exp(sigma (g1 + i g2)),  g1, g2 ~ N(0, 1) independent (std::mt19937_64(seed)),
// i.e. a multiplicative magnitude error of relative size sigma and a phase error of sigma rad, the
// residual model of the objective (model/calibration/track_objective.hpp).
//
//   auto data = calibration_cases::synthetic_receptance(truth_inputs, spec);
#pragma once

#include <cstdint>
#include <vector>

#include "model/calibration/track_objective.hpp"

namespace railvv::calibration_cases {

struct SyntheticSpec {
  std::vector<track::ReceptancePosition> positions{track::ReceptancePosition::mid_span};
  geometry::Direction direction = geometry::Direction::vertical;
  std::vector<double> frequencies_Hz;
  double noise = 0.05;  // sigma
  std::uint64_t seed = 1;
};

// `inputs.track` holds the true parameters. Returns the noisy data (file "synthetic").
calibration::ReceptanceData synthetic_receptance(const calibration::ModelInputs& inputs,
                                                 const SyntheticSpec& spec);

}  // namespace railvv::calibration_cases
