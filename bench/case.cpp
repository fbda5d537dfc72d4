#include "bench/case.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "bench/case_result.hpp"

namespace railvv::harness {

const char* to_string(CaseKind kind) {
  switch (kind) {
    case CaseKind::verification: return "verification";
    case CaseKind::validation: return "validation";
    case CaseKind::calibration: return "calibration";
  }
  return "?";
}

CaseKind kind_of(const std::string& id) {
  for (CaseKind kind : {CaseKind::verification, CaseKind::validation, CaseKind::calibration}) {
    if (id.rfind(std::string(to_string(kind)) + "/", 0) == 0) return kind;
  }
  throw std::logic_error("case id '" + id + "' must start with 'verification/', 'validation/' or 'calibration/'");
}

const char* to_string(Configuration configuration) {
  switch (configuration) {
    case Configuration::paper: return "paper";
    case Configuration::user: return "user";
    case Configuration::paper_only: return "paper configuration only";
    case Configuration::own: return "own (reads no deck)";
  }
  return "?";
}

void KeptKeys::add(const std::string& key) {
  const std::lock_guard lock(mutex_);
  keys_.insert(key);
}

std::vector<std::string> KeptKeys::sorted() const {
  const std::lock_guard lock(mutex_);
  return {keys_.begin(), keys_.end()};
}

namespace {

// The keys of `configuration` that the TOML text does not set itself (as a value or a table of
// that name); the others go to `kept`. Text that is not TOML sets nothing: Deck::parse reports it.
deck::Overrides unset_keys(std::string_view text, const std::string& name, const deck::Overrides& configuration,
                           KeptKeys& kept) {
  toml::table document;
  try {
    document = toml::parse(text, name);
  } catch (const toml::parse_error&) {
    return configuration;
  }
  deck::Overrides out;
  for (const deck::Override& o : configuration) {
    if (document.at_path(o.key).node() != nullptr) {
      kept.add(o.key);
    } else {
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace

deck::Deck CaseContext::load_deck(const std::string& relative) const {
  if (std::find(declared_decks.begin(), declared_decks.end(), relative) == declared_decks.end()) {
    throw std::logic_error("the case reads the deck " + relative + " without listing it in its Case::decks");
  }
  const std::filesystem::path file = source_dir / relative;
  std::ifstream in(file);
  if (!in) throw deck::DeckError(file.string() + ": cannot open the deck file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_deck(text.str(), file.string());
}

deck::Deck CaseContext::parse_deck(std::string_view text, const std::string& name) const {
  ++*decks_read;
  deck::Overrides all = configuration.empty() ? deck::Overrides{} : unset_keys(text, name, configuration, *kept_keys);
  all.insert(all.end(), overrides.begin(), overrides.end());
  return deck::Deck::parse(text, name, all, source_dir);
}

ResultTables CaseContext::results(const std::function<ResultTables()>& model) const {
  if (results_route.supplied && !results_route.kept) return *results_route.supplied;
  ResultTables tables = model();
  if (results_route.kept) *results_route.kept = tables;
  return results_route.supplied ? *results_route.supplied : tables;
}

void Outcome::measure(std::string quantity, double value) {
  measurements_.push_back({std::move(quantity), value, std::nullopt});
}

void Outcome::measure(std::string quantity, double value, double closed_form_reference) {
  measurements_.push_back({std::move(quantity), value, closed_form_reference});
}

void Outcome::report(std::string quantity, double value, std::string unit) {
  add_reported({std::move(quantity), value, std::move(unit)});
}

void Outcome::report_timing(std::string quantity, double value, std::string unit) {
  add_reported({std::move(quantity), value, std::move(unit), Reported::Comparison::timing});
}

void Outcome::report_zero_in_theory(std::string quantity, double value, std::string unit, double absolute_scale) {
  if (!(absolute_scale > 0.0)) {
    throw std::logic_error("reported quantity '" + quantity + "': the absolute scale of a zero in theory must be positive");
  }
  add_reported({std::move(quantity), value, std::move(unit), Reported::Comparison::zero_in_theory, absolute_scale});
}

// A baseline comparison pairs quantities by name: a name given twice would pair one run's first
// value with the other's second.
void Outcome::add_reported(Reported r) {
  const bool twice = std::any_of(reported_.begin(), reported_.end(),
                                 [&](const Reported& p) { return p.quantity == r.quantity; });
  if (twice) throw std::logic_error("reported quantity '" + r.quantity + "' reported twice");
  reported_.push_back(std::move(r));
}

void Outcome::add_figure(Figure figure) { figures_.push_back(std::move(figure)); }
void Outcome::add_table(Table table) { tables_.push_back(std::move(table)); }
void Outcome::note(std::string text) { notes_.push_back(std::move(text)); }

}  // namespace railvv::harness
