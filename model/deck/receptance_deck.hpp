// Reads the [receptance] table of a deck for either structure (keys in
// docs/deck-reference.md#receptance): `structure = "track"` (default) is read by read_receptance
// (model/deck/track_deck.hpp); `structure = "wheelset"` by read_wheelset_receptance below.
//
//   deck::Deck d = deck::Deck::load("wheelset_receptance.toml");
//   if (deck::read_receptance_structure(d.root()) == deck::ReceptanceStructure::wheelset) {
//     deck::WheelsetReceptanceRequest r = deck::read_wheelset_receptance(d.root());
//     ...   // r.options, r.at_speed ([run] speed and [curve] apply)
//   }
//
// Unknown keys, keys of the other structure and bad values are DeckErrors naming file:line, the key
// and the valid values.
#pragma once

#include "model/deck/deck.hpp"
#include "model/wheelset/wheelset_receptance.hpp"

namespace railvv::deck {

enum class ReceptanceStructure { track, wheelset };
inline constexpr parsing::NameTable<ReceptanceStructure, 2> kReceptanceStructureNames{
    {{ReceptanceStructure::track, "track"}, {ReceptanceStructure::wheelset, "wheelset"}}};
inline constexpr ReceptanceStructure kDefaultReceptanceStructure = ReceptanceStructure::track;

ReceptanceStructure read_receptance_structure(DeckTable root);
// Reads `structure` of the [receptance] table `receptance`: a reader of one structure's keys
// refuses a deck of the other, DeckError naming the key.
void require_receptance_structure(DeckTable& receptance, ReceptanceStructure structure);

struct WheelsetReceptanceRequest {
  wheelset::WheelsetReceptanceOptions options;
  bool at_speed = false;  // speed = "run": the deck's [run] speed in its [curve]; "rest" (default): standing
};
inline constexpr parsing::NameTable<bool, 2> kReceptanceSpeedNames{{{false, "rest"}, {true, "run"}}};

WheelsetReceptanceRequest read_wheelset_receptance(DeckTable root);

// Reads whichever structure the deck names (a run deck's [receptance] is checked this way).
void check_receptance(DeckTable root);

}  // namespace railvv::deck
