// Reads the [wheelset] table of a deck into wheelset::WheelsetOptions (keys and defaults in
// docs/deck-reference.md#wheelset); unknown keys are errors with file:line.
//
//   deck::Deck d = deck::Deck::load("case.toml");
//   wheelset::WheelsetOptions o = deck::read_wheelset_options(d.root());
#pragma once

#include <array>

#include "model/deck/deck.hpp"
#include "model/wheelset/wheelset_model.hpp"

namespace railvv::deck {

// The default section shipped with railvv (relative to the repository root).
inline constexpr const char* kDefaultWheelsetSection = "references/wheelsets/trailer_920_s1002.csv";
// The second shipped section, the light-design wheel with a thin S-shaped web (docs/deck-reference.md#wheelset).
inline constexpr const char* kLightWheelsetSection = "references/wheelsets/trailer_920_light_s1002.csv";

// The shipped sections by their built-in names for wheelset.section; the first is the default
// (WheelsetOptions::section is a path, which only a data root gives).
struct BuiltinWheelsetSection {
  const char* name;
  const char* file;  // under the data root
};
inline constexpr std::array<BuiltinWheelsetSection, 2> kBuiltinWheelsetSections{
    {{"trailer_920", kDefaultWheelsetSection}, {"trailer_920_light", kLightWheelsetSection}}};

// The words of wheelset.model for WheelsetOptions::rigid.
inline constexpr parsing::NameTable<bool, 2> kWheelsetModelNames{{{false, "flexible"}, {true, "rigid"}}};

wheelset::WheelsetOptions read_wheelset_options(DeckTable root);

}  // namespace railvv::deck
