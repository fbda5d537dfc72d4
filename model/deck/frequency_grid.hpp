// The frequency grid of a [receptance] table, shared by both structures: `f_min_Hz`, `f_max_Hz`
// and `points` (logarithmically spaced, both ends included), with f_max_Hz > f_min_Hz.
//
//   const deck::FrequencyGrid g = deck::read_frequency_grid(t, {o.f_min_Hz, o.f_max_Hz, o.points},
//                                                           deck::LowestFrequency::positive);
#pragma once

#include "model/deck/deck.hpp"

namespace railvv::deck {

struct FrequencyGrid {
  double f_min_Hz = 0.0;
  double f_max_Hz = 0.0;
  int points = 0;
};

// Whether f_min_Hz may be 0 (the supported track) or must be > 0 (the free wheelset, whose rigid
// modes make its receptance infinite at 0 Hz).
enum class LowestFrequency { zero_allowed, positive };

// The three keys of `t` over `defaults`; DeckError naming the key otherwise.
FrequencyGrid read_frequency_grid(DeckTable& t, const FrequencyGrid& defaults, LowestFrequency lowest);

}  // namespace railvv::deck
