#include "harness/case.hpp"

#include <algorithm>
#include <stdexcept>

namespace railvv::harness {

const char* to_string(CaseKind kind) {
  switch (kind) {
    case CaseKind::verification: return "verification";
    case CaseKind::validation: return "validation";
    case CaseKind::calibration: return "calibration";
  }
  return "?";
}

deck::Deck CaseContext::load_deck(const std::string& relative) const {
  if (std::find(declared_decks.begin(), declared_decks.end(), relative) == declared_decks.end()) {
    throw std::logic_error("the case reads the deck " + relative + " without listing it in its Case::decks");
  }
  ++*decks_read;
  return deck::Deck::load(source_dir / relative, overrides);
}

deck::Deck CaseContext::parse_deck(std::string_view text, const std::string& name) const {
  ++*decks_read;
  return deck::Deck::parse(text, name, overrides);
}

void Outcome::measure(std::string quantity, double value) {
  measurements_.push_back({std::move(quantity), value, std::nullopt});
}

void Outcome::measure(std::string quantity, double value, double closed_form_reference) {
  measurements_.push_back({std::move(quantity), value, closed_form_reference});
}

void Outcome::report(std::string quantity, double value, std::string unit) {
  reported_.push_back({std::move(quantity), value, std::move(unit)});
}

void Outcome::add_figure(Figure figure) { figures_.push_back(std::move(figure)); }
void Outcome::add_table(Table table) { tables_.push_back(std::move(table)); }
void Outcome::note(std::string text) { notes_.push_back(std::move(text)); }

}  // namespace railvv::harness
