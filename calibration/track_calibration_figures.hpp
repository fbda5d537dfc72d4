// The figures of a track calibration, for the case reports and `railvv calibrate track --figures`:
// the convergence history (rms log misfit per evaluation, global and local stage, best so far) and
// the fit against the data (magnitude with the start and fitted model; phase where measured).
//
//   for (const auto& fig : calibration_cases::calibration_figures(objective, result))
//     reports::plot_figure(fig, out_dir);
#pragma once

#include <vector>

#include "bench/case.hpp"
#include "model/calibration/track_calibration.hpp"

namespace railvv::calibration_cases {

harness::Figure convergence_figure(const calibration::CalibrationResult& r);
// Magnitude and phase of every receptance series; decay rates where the data has them.
std::vector<harness::Figure> fit_figures(const calibration::TrackObjective& objective,
                                         const calibration::CalibrationResult& r);
std::vector<harness::Figure> calibration_figures(const calibration::TrackObjective& objective,
                                                 const calibration::CalibrationResult& r);

}  // namespace railvv::calibration_cases
