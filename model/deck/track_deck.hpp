// Reads the track's sections of a deck: [track], [track.lateral], [receptance] and [curve] into the
// option structs of model/track/ (defaults: Table 1 of the paper and
// references/track/lateral_support_literature.csv; every key is documented in docs/deck-reference.md#track).
//
//   deck::Deck d = deck::Deck::load("track.toml");
//   track::TrackOptions t = deck::read_track(d.root());          // [track] + [track.lateral]
//   track::Curve c = deck::read_curve(d.root());                 // [curve]
//   track::ReceptanceOptions r = deck::read_receptance(d.root());  // structure = "track" (receptance_deck.hpp)
//
// Each reader calls finish() on its tables, so an unknown key is a DeckError with file:line.
#pragma once

#include "model/deck/deck.hpp"
#include "model/track/curve.hpp"
#include "model/track/receptance_curve.hpp"
#include "model/track/track_options.hpp"

namespace railvv::deck {

track::TrackOptions read_track(DeckTable root);
track::Curve read_curve(DeckTable root);
track::ReceptanceOptions read_receptance(DeckTable root);

}  // namespace railvv::deck
