// The registry of every case the bench knows, in registration order, with selection by glob.
//
//   CaseRegistry registry = all_cases();           // harness/all_cases.hpp
//   for (const Case* c : registry.select("verification/track/*", /*quick_only=*/true)) ...
//
// Ids are validated when added (kind prefix, lower case, unique), so a typo fails at start-up.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/case.hpp"

namespace railvv::harness {

class CaseRegistry {
 public:
  void add(Case c);
  // A case that lists no decks, its kind read from the id's first part ("verification/...").
  void add(const std::string& id, const std::string& title, bool quick, std::function<Outcome(const CaseContext&)> run);
  const std::vector<Case>& cases() const { return cases_; }
  // Cases whose id matches `glob` (shell-style: *, ?, [...]; empty matches all).
  std::vector<const Case*> select(const std::string& glob, bool quick_only) const;

 private:
  std::vector<Case> cases_;
};

// Shell-style match of a whole id; '*' also crosses '/'.
bool glob_match(const std::string& pattern, const std::string& text);

}  // namespace railvv::harness
