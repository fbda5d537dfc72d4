// The inverse of deck::read_track: [track] and [track.lateral] of a deck with every key written
// out, so that another code (or railvv) reads the scenario without railvv's defaults
// (`railvv export`, docs/external-results.md). Numbers are written in their shortest exact form:
// reading the text back with read_track gives the same TrackOptions.
//
//   const std::string text = deck::track_deck_text(options, "rail.csv");  // rail = "rail.csv"
#pragma once

#include <string>

#include "model/track/track_options.hpp"

namespace railvv::deck {

// `rail` is what the deck's `track.rail` says (a built-in name or a path relative to the deck).
std::string track_deck_text(const track::TrackOptions& options, const std::string& rail);

}  // namespace railvv::deck
