// Reads the deck's [contact] table into contact::ContactOptions (keys and defaults:
// docs/deck-reference.md#contact). Unknown keys, wrong types and values out of range are deck::DeckError naming
// the file, line and key.
//
//   deck::Deck d = deck::Deck::load("case.toml");
//   contact::ContactOptions o = deck::read_contact_options(d.root());
#pragma once

#include "model/contact/contact_options.hpp"
#include "model/deck/deck.hpp"

namespace railvv::deck {

// Reads root's [contact] (absent: all defaults) and finishes it.
contact::ContactOptions read_contact_options(DeckTable root);

}  // namespace railvv::deck
