// Calibration benchmarks: a vertical track calibration over 200 frequencies (<= 60 s on
// one core): the example deck's 50 %-off start, its [calibration] stages (GN_DIRECT_L 200
// evaluations, then LN_BOBYQA to x_tolerance), on synthetic mid-span receptances at Table 1 values
// with 5 % noise.
#include "calibration/synthetic_data.hpp"
#include "harness/perf.hpp"
#include "model/calibration/track_calibration.hpp"
#include "model/deck/calibration_deck.hpp"

namespace railvv::harness {

void add_calibration_perf(PerfRegistry& registry) {
  registry.add({"calibration/track-vertical",
                "Vertical track calibration, 200 frequencies, 5 parameters (DIRECT-L + BOBYQA)",
                [](const PerfContext& ctx) {
                  PerfResult r;
                  const deck::Deck d =
                      deck::Deck::load(ctx.source_dir / "calibration" / "examples" / "track_calibration.toml");
                  const calibration::ModelInputs start = deck::read_model_inputs(d.root());
                  const calibration::CalibrationOptions options = deck::read_calibration(d.root(), start.track);
                  calibration::ModelInputs truth = start;
                  for (const auto& p : options.parameters)
                    calibration::set_value(truth.track, p.id, calibration::value(track::TrackOptions{}, p.id));
                  calibration_cases::SyntheticSpec spec;
                  spec.frequencies_Hz = track::log_frequencies(20.0, 2000.0, 200);
                  const calibration::TrackObjective objective(
                      {calibration_cases::synthetic_receptance(truth, spec), std::nullopt}, start,
                      options.objective);
                  calibration::CalibrationResult res;
                  const double t = time_best_of(1, [&] { res = calibration::calibrate_track(objective, options); });
                  const int evaluations = res.global_evaluations + res.local_evaluations;
                  r.figures.push_back({"calibration time", t, "s", "<= 60 s", t <= 60.0});
                  r.figures.push_back({"per evaluation", 1e3 * t / evaluations, "ms", "", std::nullopt});
                  r.notes.push_back(std::to_string(evaluations) + " evaluations (" +
                                    std::to_string(res.global_evaluations) + " global, " +
                                    std::to_string(res.local_evaluations) +
                                    " local) (the time includes the identifiability Jacobian); rms log misfit " +
                                    std::to_string(res.misfit));
                  return r;
                }});
}

}  // namespace railvv::harness
