// The user's own configuration for `railvv bench --deck USER.toml`: the deck read and checked as a
// run deck (every table of model/deck/scenario_deck.hpp, so that a bad key or value fails before
// any case runs, naming USER.toml, the line and the key), then flattened into one override per
// value (`track.pad_stiffness_N_per_m = 3e8`, origin "USER.toml:2:1") that the harness sets over
// the decks of every case whose references are analytic (harness::CaseContext::configuration).
//
//   deck::Overrides configuration = harness::read_user_deck("my_track.toml");  // deck::DeckError
//
// A string naming a file, resolved like any deck path (USER.toml's folder, then the repository
// root), becomes that file's absolute path, so that it still names the same file over a case's
// deck elsewhere. Arrays and dates have no place in a deck and are an error.
#pragma once

#include <filesystem>

#include "model/deck/deck.hpp"

namespace railvv::harness {

deck::Overrides read_user_deck(const std::filesystem::path& file);

}  // namespace railvv::harness
