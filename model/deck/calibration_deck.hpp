// Reads the [calibration] section of a deck into calibration::CalibrationOptions, and writes the
// fitted deck: the input deck with the fitted values in [track] / [track.lateral].
//
//   deck::Deck d = deck::Deck::load("track.toml");
//   track::TrackOptions start = deck::read_track(d.root());
//   calibration::CalibrationOptions c = deck::read_calibration(d.root(), start);
//   ...
//   std::string text = deck::fitted_deck_text(d.file(), result.fitted, fitted_ids, "# comment\n");
//
// [calibration] keys (every one documented in docs/deck-reference.md#calibration):
//   phase, phase_weight, band_weights, bound_factor
//   [calibration.fit]     one key per fitted parameter (names: calibration::parameter_names()),
//                         each an inline table { lower = .., upper = .. } (either may be left out:
//                         deck value / or * bound_factor); no [calibration.fit] table: the default
//                         set (vertical pad, sleeper, ballast) within bound_factor
//   [calibration.global]  algorithm = "GN_DIRECT_L" | "GN_CRS2_LM" | "none", max_evaluations, seed
//   [calibration.local]   algorithm = "LN_BOBYQA" | "LN_SBPLX" | "LN_COBYLA" | "none",
//                         max_evaluations, x_tolerance, f_tolerance
//   (the names: model/calibration/nlopt_algorithm.hpp)
// Each table is finish()ed: an unknown key is a DeckError with file:line and the valid keys.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "model/calibration/track_calibration.hpp"
#include "model/deck/deck.hpp"

namespace railvv::deck {

calibration::CalibrationOptions read_calibration(DeckTable root, const track::TrackOptions& start);

// What the track model of a calibration is: [track] (the starting point), [curve], the rail
// section it names, and the [receptance] loading of the measurement.
calibration::ModelInputs read_model_inputs(DeckTable root);

// `band_weights` text: "f_lo-f_hi:weight, ..." in Hz, e.g. "20-100:2, 100-2000:1".
std::vector<calibration::BandWeight> parse_band_weights(const std::string& text, DeckTable& table);

// The TOML text of `input` with every fitted parameter (and the sleeper roll inertia, which
// follows the sleeper mass) set to its value in `fitted`; all other tables and keys kept (the
// input's comments are not: toml++ writes the data). `header` is put first (comment lines).
std::string fitted_deck_text(const std::filesystem::path& input, const track::TrackOptions& fitted,
                             const std::vector<calibration::TrackParameter>& parameters,
                             const std::string& header);

}  // namespace railvv::deck
