#include "harness/user_deck.hpp"

#include <toml++/toml.h>

#include "model/deck/scenario_deck.hpp"

namespace railvv::harness {

namespace {

std::string where(const std::filesystem::path& file, const toml::node& n) {
  return file.string() + ":" + std::to_string(n.source().begin.line) + ":" + std::to_string(n.source().begin.column);
}

void flatten(const toml::table& table, const std::string& prefix, const deck::Deck& deck, deck::Overrides& out) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    const std::string origin = where(deck.file(), node);
    if (const toml::table* sub = node.as_table()) {
      flatten(*sub, key, deck, out);
    } else if (auto f = node.value_exact<double>()) {
      out.push_back({key, *f, origin});
    } else if (auto i = node.value_exact<int64_t>()) {
      out.push_back({key, static_cast<long>(*i), origin});
    } else if (auto b = node.value_exact<bool>()) {
      out.push_back({key, *b, origin});
    } else if (auto s = node.value_exact<std::string>()) {
      const std::filesystem::path resolved = deck.resolve(*s);
      const bool names_file = !s->empty() && std::filesystem::is_regular_file(resolved);
      out.push_back({key, names_file ? std::filesystem::absolute(resolved).string() : *s, origin});
    } else {
      throw deck::DeckError(origin + ": key '" + key +
                            "': expected a number, an integer, a boolean or a string (no deck key takes an array or a date)");
    }
  }
}

}  // namespace

deck::Overrides read_user_deck(const std::filesystem::path& file) {
  const deck::Deck deck = deck::Deck::load(file);
  deck::read_scenario(deck);  // every table and key checked, with USER.toml's lines
  toml::table document;
  try {
    document = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw deck::DeckError(file.string() + ": not valid TOML: " + std::string(e.description()));
  }
  deck::Overrides out;
  flatten(document, "", deck, out);
  return out;
}

}  // namespace railvv::harness
