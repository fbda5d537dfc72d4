// The built-in data of the source tree that a deck names or implies (the UIC60 rail section,
// Kalker's creep coefficients, the ISO 3095 roughness limit), as paths under a data root: the deck
// layer puts these paths in the option structs, and the model below it opens only the paths it is
// given (docs/architecture.md, "Built-in data"). A deck resolves against its own root
// (deck::DeckTable::data_root()); code that builds option structs without a deck (tests, cases whose
// configuration is fixed) passes the root it runs under:
//
//   track::TrackOptions t;                                          // rail "UIC60"
//   t.rail_file = deck::builtin_rail_file(ctx.source_dir, t.rail);  // std::invalid_argument if unknown
//   contact::ContactOptions c;
//   c.kalker_table_file = deck::kalker_table_file(ctx.source_dir);
#pragma once

#include <filesystem>
#include <string>

namespace railvv::deck {

inline constexpr const char* kBuiltinRail = "UIC60";
inline constexpr const char* kIso3095 = "ISO3095";

// The section file of a built-in rail name ("UIC60").
std::filesystem::path builtin_rail_file(const std::filesystem::path& root, const std::string& name);
// Kalker 1990 Table E.3 (model/contact/kalker.hpp).
std::filesystem::path kalker_table_file(const std::filesystem::path& root);
// ISO 3095's rail roughness limit spectrum, the built-in [excitation] spectrum.
std::filesystem::path iso3095_spectrum_file(const std::filesystem::path& root);

}  // namespace railvv::deck
