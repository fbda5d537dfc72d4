// The one shape of an enum's table of names, the words a deck, a command line or a written file
// uses for its values: `std::array<std::pair<Enum, const char*>, N>`, declared once beside the
// enum, so that the reader (DeckTable::choice in model/deck/deck.hpp, a CLI11 transformer), the
// writer and the docs share one spelling.
//
//   inline constexpr std::array<std::pair<Integrator, const char*>, 2> kIntegratorNames{...};
//   const char* text = parsing::name_of(kIntegratorNames, Integrator::fast);       // "fast"
//   std::optional<Integrator> i = parsing::value_named(kIntegratorNames, "fast");   // empty: not a name
//   opt->check(CLI::IsMember(parsing::names_of(kIntegratorNames)));                 // a command line's
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace railvv::parsing {

template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, const char*>, N>;

// "?" for a value the table leaves out (a table is meant to name every value).
template <class Enum, std::size_t N>
constexpr const char* name_of(const NameTable<Enum, N>& names, Enum value) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  return "?";
}

template <class Enum, std::size_t N>
std::optional<Enum> value_named(const NameTable<Enum, N>& names, std::string_view text) {
  for (const auto& [v, name] : names)
    if (text == name) return v;
  return std::nullopt;
}

// The names in the table's order (the valid values, for a message or a command line's check).
template <class Enum, std::size_t N>
std::vector<std::string> names_of(const NameTable<Enum, N>& names) {
  std::vector<std::string> out;
  for (const auto& entry : names) out.emplace_back(entry.second);
  return out;
}

}  // namespace railvv::parsing
