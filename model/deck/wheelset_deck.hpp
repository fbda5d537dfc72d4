// Reads the [wheelset] table of a deck into wheelset::WheelsetOptions (keys and defaults in
// docs/deck-reference.md#wheelset); unknown keys are errors with file:line.
//
//   deck::Deck d = deck::Deck::load("case.toml");
//   wheelset::WheelsetOptions o = deck::read_wheelset_options(d.root());
#pragma once

#include "model/deck/deck.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::deck {

// The default section shipped with railvv (relative to the repository root).
inline constexpr const char* kDefaultWheelsetSection = "references/wheelsets/trailer_920_s1002.csv";
// The second shipped section, the light-design wheel with a thin S-shaped web (docs/deck-reference.md#wheelset).
inline constexpr const char* kLightWheelsetSection = "references/wheelsets/trailer_920_light_s1002.csv";

wheelset::WheelsetOptions read_wheelset_options(DeckTable root);

}  // namespace railvv::deck
